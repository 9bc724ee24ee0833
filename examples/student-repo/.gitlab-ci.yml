# The same push-time check on GitLab: answers.yaml against the kit's key-less bank. It cannot tell
# a right answer from a wrong one; grading happens where the key is (see docs/trust.md in cvgrader).
check:
  image: python:3.12
  variables:
    CVGRADER: "cvgrader @ git+https://github.com/your-course/cvgrader@v0.1.0"
  script:
    - pip install "$CVGRADER"
    - cvgrade submit answers.yaml --exercises kit/exercises
