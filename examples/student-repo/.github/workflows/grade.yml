# Checks answers.yaml on every push against the kit's key-less bank (kit/exercises, from
# `cvgrade release`): every answer can be read, has the shape asked for and names the right parts.
# This repository holds no key and no course secret, so it cannot grade: your answers are graded
# where the key is (your course's runner, Gradescope or the course server) when you hand them in.
# See docs/trust.md in cvgrader: setup (c).
name: Check answers
on:
  push:
  workflow_dispatch:
permissions:
  contents: read
jobs:
  check:
    runs-on: ubuntu-latest
    timeout-minutes: 10
    env:
      # Where your course keeps cvgrader (a tag of its repository, or a wheel it publishes).
      CVGRADER: "cvgrader @ git+https://github.com/your-course/cvgrader@v0.1.0"
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - name: Install cvgrader
        run: pip install "$CVGRADER"
      - name: Check that answers.yaml can be read
        id: cvgrade
        run: cvgrade submit answers.yaml --exercises kit/exercises
