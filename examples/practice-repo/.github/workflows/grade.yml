# Practice (setup (a) of docs/trust.md in cvgrader): grades answers.yaml on every push with the
# bank cvgrader ships, so whoever reads this repository can read the key too. The points go to
# GitHub Classroom, the feedback to the run's summary and as annotations on answers.yaml, a JUnit
# report and the HTML report as an artifact. For graded work, use examples/student-repo (the kit's
# key-less check) and grade where the key is.
name: Grade
on:
  push:
  workflow_dispatch:
permissions:
  actions: read
  contents: read
  checks: write  # the JUnit report step publishes a check run
jobs:
  grade:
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
      - name: Grade answers.yaml
        id: cvgrade
        run: cvgrade submit answers.yaml --classroom --junit junit.xml --report report.html --fail-under 50
      - name: Report the points to GitHub Classroom
        if: always()
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          CVGRADE_RESULTS: "${{ steps.cvgrade.outputs.result }}"
        with:
          runners: cvgrade
      - name: Show the JUnit report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: junit.xml
      - name: Keep the feedback report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: feedback
          path: |
            report.html
            junit.xml
