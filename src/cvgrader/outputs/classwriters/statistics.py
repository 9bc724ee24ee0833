"""Classical test statistics of a class's scores: item facility and discrimination, Cronbach's α, its SEM, a histogram.

Pure functions of numbers. Each returns None where the statistic is undefined (too few students,
no spread), never NaN. Variances and covariances divide by n − 1, as Moodle's quiz statistics do
(core_question\\statistics\\questions\\calculator, secondary_question_walker); α and the
correlations are ratios, so the choice cancels out of them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

# Moodle's quiz statistics mark a question "dubious" when its discriminative efficiency is under
# 15 % (mod/quiz/report/statistics/statistics_table.php, is_dubious_question).
DUBIOUS_BELOW = 0.15


def mean(values: Sequence[float]) -> float | None:
    """The arithmetic mean; None for no values."""
    return sum(values) / len(values) if values else None


def variance(values: Sequence[float]) -> float | None:
    """The sample variance (divided by n − 1); None for fewer than two values."""
    if len(values) < 2:
        return None
    centre = sum(values) / len(values)
    return sum((value - centre) ** 2 for value in values) / (len(values) - 1)


def standard_deviation(values: Sequence[float]) -> float | None:
    """The sample standard deviation; None for fewer than two values."""
    spread = variance(values)
    return None if spread is None else math.sqrt(spread)


def covariance(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    """The sample covariance of paired values; None for fewer than two pairs. Raises ValueError for unpaired lists."""
    if len(xs) != len(ys):
        raise ValueError(f"covariance needs paired values, got {len(xs)} and {len(ys)}")
    if len(xs) < 2:
        return None
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / (len(xs) - 1)


def correlation(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    """Pearson's r; None for fewer than two pairs or where either side does not vary."""
    shared = covariance(xs, ys)
    vx, vy = variance(xs), variance(ys)
    if shared is None or not vx or not vy:
        return None
    return max(-1.0, min(1.0, shared / math.sqrt(vx * vy)))


def median(values: Sequence[float]) -> float | None:
    """The middle value (the mean of the two middle ones for an even count); None for no values."""
    if not values:
        return None
    ordered = sorted(values)
    middle = len(ordered) // 2
    return ordered[middle] if len(ordered) % 2 else (ordered[middle - 1] + ordered[middle]) / 2


def item_rest(item: Sequence[float], totals: Sequence[float]) -> list[float]:
    """Each student's score on the rest of the test: their total less this item. Raises ValueError for unpaired lists."""
    return [total - score for score, total in zip(item, totals, strict=True)]


def discrimination_index(item: Sequence[float], totals: Sequence[float]) -> float | None:
    """The corrected item–total correlation: r between the item and the rest of the test (Moodle's
    discrimination index, as a fraction rather than a percentage)."""
    return correlation(item, item_rest(item, totals))


def discriminative_efficiency(item: Sequence[float], totals: Sequence[float]) -> float | None:
    """The item–rest covariance as a fraction of the largest it could be with these same scores, reached
    when both are sorted alike (Moodle's discriminative efficiency); None where that maximum is 0."""
    rest = item_rest(item, totals)
    shared = covariance(item, rest)
    best = covariance(sorted(item), sorted(rest))
    if shared is None or not best:
        return None
    return shared / best


def cronbach_alpha(scores: Sequence[Sequence[float]]) -> float | None:
    """Cronbach's α of a students × items table of scores: k/(k − 1) · (1 − Σ item variances / total variance).

    None with fewer than two items or two students, or when the totals do not vary. Raises
    ValueError for rows of unequal length.
    """
    if len(scores) < 2:
        return None
    k = len(scores[0])
    if any(len(row) != k for row in scores):
        raise ValueError("every student needs a score on every item")
    if k < 2:
        return None
    total_variance = variance([sum(row) for row in scores])
    if not total_variance:
        return None
    item_variances = sum(variance([row[j] for row in scores]) or 0.0 for j in range(k))
    return k / (k - 1) * (1 - item_variances / total_variance)


def standard_error_of_measurement(totals: Sequence[float], alpha: float | None) -> float | None:
    """SD · √(1 − α), in points: how far an observed total typically lies from the student's true score."""
    spread = standard_deviation(totals)
    if spread is None or alpha is None:
        return None
    return spread * math.sqrt(max(0.0, 1 - alpha))


@dataclass(frozen=True, slots=True)
class Bin:
    """A histogram bin: how many scores lie from `low` up to `high`."""

    low: float
    high: float  # exclusive, except for the last bin, which holds the maximum score
    count: int


_NICE_STEPS = (1, 2, 2.5, 5)


def bin_width(maximum: float, max_bins: int = 20) -> float:
    """The smallest of 1, 2, 2.5, 5 × 10ⁿ that covers 0..maximum in at most `max_bins` bins."""
    if maximum <= 0:
        return 1.0
    exponent = math.floor(math.log10(maximum / max_bins))
    for power in (exponent, exponent + 1):
        for step in _NICE_STEPS:
            width = step * 10.0 ** power
            if math.ceil(maximum / width - 1e-9) <= max_bins:
                return width
    return 10.0 ** (exponent + 2)  # not reached: 1 × 10^(exponent + 1) always fits


def histogram(scores: Sequence[float], maximum: float, max_bins: int = 20) -> list[Bin]:
    """The scores counted in equal bins from 0 to `maximum` (at most `max_bins` of them); a score outside
    0..maximum is counted in the first or last bin."""
    width = bin_width(maximum, max_bins)
    count = max(1, math.ceil(maximum / width - 1e-9))
    counts = [0] * count
    for score in scores:
        index = min(count - 1, max(0, math.floor(score / width + 1e-9)))
        counts[index] += 1
    return [Bin(i * width, min(maximum, (i + 1) * width) if i == count - 1 else (i + 1) * width, counts[i])
            for i in range(count)]
