# The documentation site: `mkdocs build --strict` (run by .ci/run; pip install -e '.[docs]').
site_name: cvgrader
site_description: Auto-grading exercises of a computer-vision course, with exact keys and teaching feedback.
docs_dir: docs
# Pages link to each other as files (student.html), so the built site also works opened from disk.
use_directory_urls: false
exclude_docs: |
  hooks/
theme:
  name: material
  font: false  # no web fonts fetched from elsewhere: the site makes no request off its own host
  features:
    - navigation.sections
    - navigation.top
    - toc.follow
    - search.highlight
    - content.code.copy
plugins:
  - search
hooks:
  - docs/hooks/schema_tables.py  # the spec-fields page's tables, from schema/exercise.schema.json
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - attr_list
  - admonition
  - pymdownx.superfences
  - mkdocs-click  # the Commands page, from cvgrader.cli's click group
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Guides:
      - Students: student.md
      - "Instructors: grading a class": instructor.md
      - "Instructors: the roster and LMS exports": lms.md
      - "Instructors: submission times, part names, copies": class-grading.md
      - "TAs: review, regrade, deadlines": ta.md
      - "Authors: the exercise spec": author.md
      - "Authors: the formula kind": formula.md
      - "Authors: per-student variants": variants.md
      - "CI: Classroom, GitLab, Gradescope": ci.md
      - Extenders: extender.md
      - "The course server": server.md
      - "The course server in Canvas and Moodle (LTI 1.3)": lti.md
  - Reference:
      - Commands: cli.md
      - Spec fields: spec-fields.md
      - Answer notation: notation.md
      - "Course config (cvgrade.toml)": config.md
      - "Where the key lives": trust.md
      - "Credit: follow-through and form": credit.md
      - "Security: what is trusted": security.md
      - Exit codes: exit-codes.md
  - Benchmarks: benchmarks.md
  - Architecture: architecture.md
  - Dependencies, and why: dependencies.md
