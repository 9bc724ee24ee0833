# The exercise repository's CI: a broken spec, a wrong key, an invisible mistake, a prompt that
# does not render or a biased choice question fails the run before students see the set.
name: Check exercises
on:
  push:
  pull_request:
permissions:
  contents: read
jobs:
  check:
    runs-on: ubuntu-latest
    timeout-minutes: 15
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
      - name: Check every spec, key, mistake, prompt and choice question
        run: cvgrade check exercises
