# The same check on GitLab: problems also appear in merge requests as Code Quality findings.
check:
  image: python:3.12
  variables:
    CVGRADER: "cvgrader @ git+https://github.com/your-course/cvgrader@v0.1.0"
  script:
    - pip install "$CVGRADER"
    - cvgrade check exercises --codequality gl-code-quality-report.json
  artifacts:
    when: always
    reports:
      codequality: gl-code-quality-report.json
