"""class-report.html: one self-contained page for the instructor on how the class did, from a Jinja2 template."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TextIO

from jinja2 import ChoiceLoader, Environment, FileSystemLoader, StrictUndefined

from cvgrader.io import paths
from cvgrader.grading.class_results import ClassResults
from cvgrader.core.formatting import points
from cvgrader.outputs.classwriters.analysis import ClassAnalysis, analyse
from cvgrader.outputs.classwriters.base import ClassOutputOptions, Notes, class_writer
from cvgrader.outputs.classwriters.statistics import Bin

TEMPLATE = "class-report.html.j2"


@dataclass(frozen=True, slots=True)
class Bar:
    """One bar of the histogram, in the SVG's own units."""

    x: float
    y: float
    width: float
    height: float
    count: int
    label: str  # the scores it counts, e.g. "10–15"


@dataclass(frozen=True, slots=True)
class Chart:
    width: int
    height: int
    left: int
    bottom: int  # the y of the x axis
    bars: tuple[Bar, ...]
    x_ticks: tuple[tuple[float, str], ...]  # (x, label)
    y_ticks: tuple[tuple[float, str], ...]  # (y, label)


def chart(bins: tuple[Bin, ...], *, width: int = 640, height: int = 240) -> Chart:
    """The histogram's geometry: bars scaled to the largest count, ticks at each bin's edge and at whole counts."""
    left, right, top, bottom = 44, 12, 12, height - 36
    plot_width, plot_height = width - left - right, bottom - top
    tallest = max((b.count for b in bins), default=0) or 1
    step = plot_width / max(1, len(bins))
    bars = tuple(Bar(left + i * step + 1, bottom - plot_height * b.count / tallest, max(1.0, step - 2),
                     plot_height * b.count / tallest, b.count, f"{points(b.low)}–{points(b.high)}")
                 for i, b in enumerate(bins))
    x_ticks = tuple((left + i * step, points(b.low)) for i, b in enumerate(bins))
    x_ticks += ((left + len(bins) * step, points(bins[-1].high)),) if bins else ()
    every = max(1, -(-tallest // 5))  # at most about five count labels
    y_ticks = tuple((bottom - plot_height * count / tallest, str(count)) for count in range(0, tallest + 1, every))
    return Chart(width, height, left, bottom, bars, x_ticks, y_ticks)


def render_class_report(results: ClassResults, *, templates: Path | None = None,
                        analysis: ClassAnalysis | None = None) -> str:
    """The class report page; a course's `templates` folder may override the bundled class-report.html.j2."""
    analysis = analysis if analysis is not None else analyse(results)
    return _environment(templates).get_template(TEMPLATE).render(
        results=results, analysis=analysis, test=analysis.test, chart=chart(analysis.test.histogram),
        pending=[waiting for item in analysis.items for waiting in item.pending])


@class_writer("class-report", "class-report.html")
def write_class_report(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """The class report: score distribution, each exercise's statistics and wrong answers, reliability, copying."""
    out.write(render_class_report(results, templates=options.templates,
                                  analysis=analyse(results, options.answer_types)))
    return ()


@lru_cache(maxsize=8)
def _environment(templates: Path | None) -> Environment:
    # Kept: compiling the template costs more than rendering a class's report. Jinja2's loader
    # checks the file's modification time, so an edited course template is compiled again.
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]), autoescape=True,
                      undefined=StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters.update(points=points, percent=percent, fixed=fixed)
    return env


def percent(fraction: float | None) -> str:
    """A share as a whole percentage, "–" where there is none."""
    return "–" if fraction is None else f"{100 * fraction:.0f} %"


def fixed(value: float | None, digits: int = 2) -> str:
    """A statistic to `digits` decimals, "–" where it is undefined."""
    return "–" if value is None else f"{value:.{digits}f}"
