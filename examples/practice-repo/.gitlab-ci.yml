# Practice (setup (a) of docs/trust.md): the same grading on GitLab, with the bank cvgrader ships;
# the JUnit report shows per exercise in merge requests and pipelines.
grade:
  image: python:3.12
  variables:
    CVGRADER: "cvgrader @ git+https://github.com/your-course/cvgrader@v0.1.0"
  script:
    - pip install "$CVGRADER"
    # GitLab names who pushed; --student binds that id, so a student: line cannot choose another's numbers.
    - cvgrade submit answers.yaml --student "$GITLAB_USER_LOGIN" --junit junit.xml --report report.html --fail-under 50
  artifacts:
    when: always
    paths:
      - report.html
      - junit.xml
    reports:
      junit: junit.xml
