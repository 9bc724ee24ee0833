"""The results as JUnit XML, for GitLab's `artifacts:reports:junit` and GitHub's JUnit reporters.

One testcase per exercise (classname the assignment, name "<id> <title>"), a `failure` for each
answer not fully right, an `error` for an item cvgrader failed to grade, `skipped` for answers a
person grades; the points in `system-out`. Student text is XML-escaped, and characters XML 1.0
cannot hold at all are replaced.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TextIO

from cvgrader.core.formatting import points
from cvgrader.core.results import GradedSubmission, Status
from cvgrader.outputs.writers.base import OutputOptions, writer
from cvgrader.outputs.writers.feedback import WAITING, clip, feedback_lines, score_text

# XML 1.0 has no way to write these, escaped or not: a parser rejects the whole file.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
MAX_MESSAGE = 1000  # a failure's message attribute is one line in most viewers


def xml_text(text: object) -> str:
    """Text as XML 1.0 can carry it: every character it cannot hold becomes U+FFFD."""
    return _NOT_XML.sub("\ufffd", str(text))


def _seconds(value: float) -> str:
    """A time as every JUnit schema reads it: seconds, at most three decimals (Surefire's, and Jenkins' xunit)."""
    return f"{max(0.0, value):.3f}"


_START = '<?xml version="1.0" encoding="UTF-8"?>\n<testsuites name="cvgrader" '  # how write_junit starts


@writer("junit", recognises=lambda head: head.startswith(_START), noun="JUnit file")
def write_junit(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """JUnit XML: one testcase per exercise, a failure with the feedback for each answer not fully right."""
    timings = options.extra.get("timings", {})
    suite_name = xml_text(graded.assignment)
    counts = {"failures": 0, "errors": 0, "skipped": 0}
    cases = []
    seen: set[str] = set()
    if graded.unreadable is not None:  # nothing was read: a first testcase, the answers file, says why
        name = Path(options.extra.get("annotation_path") or options.answers_path or "answers.yaml").name
        case = ET.Element("testcase", {"classname": suite_name, "name": xml_text(name), "time": _seconds(0.0)})
        ET.SubElement(case, "failure", {"message": clip(xml_text(graded.unreadable), MAX_MESSAGE),
                                        "type": "unreadable"}).text = xml_text(graded.unreadable)
        counts["failures"] += 1
        seen.add(case.get("name") or "")
        cases.append(case)
    for item in graded.items:
        name = base = xml_text(f"{item.exercise.id} {item.exercise.title}".strip())
        copy = 1
        while name in seen:  # GitLab keeps only the first of a duplicate (classname, name) pair
            copy += 1
            name = f"{base} ({copy})"
        seen.add(name)
        case = ET.Element("testcase", {"classname": suite_name, "name": name,
                                       "time": _seconds(timings.get(item.exercise.id, 0.0))})
        lines = [xml_text(line) for line in feedback_lines(item)]
        if item.status is Status.ERROR:
            counts["errors"] += 1
            ET.SubElement(case, "error", {"message": clip(lines[0], MAX_MESSAGE), "type": "cvgrader"}).text = \
                "\n".join(lines)
        elif item.status in WAITING:
            counts["skipped"] += 1
            ET.SubElement(case, "skipped", {"message": xml_text(f"{item.status.value}: your teacher grades this")})
        elif item.status is not Status.CORRECT:
            counts["failures"] += 1
            ET.SubElement(case, "failure", {"message": clip(lines[0], MAX_MESSAGE), "type": item.status.value}).text = \
                "\n".join(lines)
        ET.SubElement(case, "system-out").text = f"{score_text(item)} ({item.status.value})"
        cases.append(case)
    total_time = _seconds(sum(timings.values()))
    attributes = {"name": suite_name, "tests": str(len(cases)), **{k: str(v) for k, v in counts.items()},
                  "time": total_time}
    # Jenkins' xunit schema (junit-10.xsd) allows no `skipped` on <testsuites>: the suite carries it.
    root = ET.Element("testsuites", {**{k: v for k, v in attributes.items() if k != "skipped"}, "name": "cvgrader"})
    suite = ET.SubElement(root, "testsuite", attributes)
    properties = ET.SubElement(suite, "properties")
    for key, value in (("student", graded.student or ""), ("score", points(graded.score)),
                       ("max_score", points(graded.max_score))):
        ET.SubElement(properties, "property", {"name": key, "value": xml_text(value)})
    suite.extend(cases)
    if graded.warnings:
        ET.SubElement(suite, "system-err").text = xml_text("\n".join(graded.warnings))
    ET.indent(root)
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    out.write(ET.tostring(root, encoding="unicode"))
    out.write("\n")
