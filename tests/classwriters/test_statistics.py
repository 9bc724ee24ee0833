"""The class statistics against values computed independently: numpy, and small tables worked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cvgrader.outputs.classwriters import statistics as st


def numpy_alpha(table: np.ndarray) -> float:
    k = table.shape[1]
    return k / (k - 1) * (1 - table.var(axis=0, ddof=1).sum() / table.sum(axis=1).var(ddof=1))


@pytest.fixture(scope="module")
def table() -> np.ndarray:
    """30 students × 6 items of 0..2 points in halves, correlated through a shared ability."""
    rng = np.random.default_rng(7)
    ability = rng.normal(size=(30, 1))
    return np.clip(np.round((1 + ability + rng.normal(scale=0.8, size=(30, 6))) * 2) / 2, 0, 2)


def test_alpha_matches_numpy(table: np.ndarray) -> None:
    assert st.cronbach_alpha(table.tolist()) == pytest.approx(numpy_alpha(table), rel=1e-12)


def test_alpha_by_hand() -> None:
    # Two items that always agree: item variances 1/3 each, total variance 4/3, so α = 2 · (1 − (2/3)/(4/3)) = 1.
    assert st.cronbach_alpha([[1, 1], [0, 0], [1, 1], [0, 0]]) == pytest.approx(1.0)
    # Two unrelated items: total variance 2/3 equals the sum of the item variances, so α = 0.
    assert st.cronbach_alpha([[1, 1], [0, 1], [1, 0], [0, 0]]) == pytest.approx(0.0)
    # Items that disagree make α negative: totals all equal would be undefined, so one student breaks the tie.
    assert st.cronbach_alpha([[1, 0], [0, 1], [1, 0], [1, 1]]) < 0


def test_sem_matches_numpy(table: np.ndarray) -> None:
    totals = table.sum(axis=1)
    alpha = numpy_alpha(table)
    expected = totals.std(ddof=1) * math.sqrt(1 - alpha)
    assert st.standard_error_of_measurement(totals.tolist(), st.cronbach_alpha(table.tolist())) == \
        pytest.approx(expected, rel=1e-12)


def test_discrimination_is_numpys_item_rest_correlation(table: np.ndarray) -> None:
    totals = table.sum(axis=1)
    for j in range(table.shape[1]):
        expected = np.corrcoef(table[:, j], totals - table[:, j])[0, 1]
        assert st.discrimination_index(table[:, j].tolist(), totals.tolist()) == pytest.approx(expected, rel=1e-12)


def test_discriminative_efficiency_by_hand() -> None:
    # item (0, 1, 1), totals (1, 2, 3): rest (1, 1, 2) is already sorted like the item, so the
    # covariance (1/6) is the largest possible and the efficiency is 1.
    assert st.discriminative_efficiency([0, 1, 1], [1, 2, 3]) == pytest.approx(1.0)
    # item (1, 0, 1), totals (1, 2, 3): rest (0, 2, 2); covariance −1/3, the sorted pairing's 2/3: −0.5.
    assert st.discriminative_efficiency([1, 0, 1], [1, 2, 3]) == pytest.approx(-0.5)
    assert st.covariance([1, 0, 1], [0, 2, 2]) == pytest.approx(-1 / 3)


def test_discriminative_efficiency_matches_numpy(table: np.ndarray) -> None:
    totals = table.sum(axis=1)
    for j in range(table.shape[1]):
        item, rest = table[:, j], totals - table[:, j]
        expected = np.cov(item, rest, ddof=1)[0, 1] / np.cov(np.sort(item), np.sort(rest), ddof=1)[0, 1]
        assert st.discriminative_efficiency(item.tolist(), totals.tolist()) == pytest.approx(expected, rel=1e-12)


def test_mean_median_variance_match_numpy(table: np.ndarray) -> None:
    totals = table.sum(axis=1).tolist()
    assert st.mean(totals) == pytest.approx(np.mean(totals))
    assert st.median(totals) == pytest.approx(np.median(totals))
    assert st.median(totals[:-1]) == pytest.approx(np.median(totals[:-1]))  # an odd count
    assert st.variance(totals) == pytest.approx(np.var(totals, ddof=1))
    assert st.standard_deviation(totals) == pytest.approx(np.std(totals, ddof=1))


def test_one_student_leaves_spread_undefined() -> None:
    assert st.mean([7]) == 7 and st.median([7]) == 7
    assert st.variance([7]) is None and st.standard_deviation([7]) is None
    assert st.cronbach_alpha([[1, 2, 3]]) is None
    assert st.correlation([1], [2]) is None
    assert st.discrimination_index([1], [3]) is None and st.discriminative_efficiency([1], [3]) is None
    assert st.standard_error_of_measurement([7], None) is None


def test_zero_variance_leaves_ratios_undefined() -> None:
    same = [[1, 1], [1, 1], [1, 1]]
    assert st.cronbach_alpha(same) is None
    assert st.discrimination_index([1, 1, 1], [3, 4, 5]) is None  # the item does not vary
    assert st.discrimination_index([0, 1, 2], [2, 3, 4]) is None  # the rest does not vary
    assert st.discriminative_efficiency([1, 1, 1], [3, 4, 5]) is None
    assert st.variance([2, 2, 2]) == 0


def test_all_missing() -> None:
    assert st.mean([]) is None and st.median([]) is None and st.variance([]) is None
    assert st.cronbach_alpha([]) is None
    assert [b.count for b in st.histogram([], 60)] == [0] * 12


def test_one_item_has_no_alpha_and_ragged_tables_are_refused() -> None:
    assert st.cronbach_alpha([[1], [2], [0]]) is None
    with pytest.raises(ValueError):
        st.cronbach_alpha([[1, 2], [1]])
    with pytest.raises(ValueError):
        st.covariance([1, 2], [1])


@pytest.mark.parametrize("maximum, width, bins", [(60, 5, 12), (7, 0.5, 14), (2, 0.1, 20), (100, 5, 20),
                                                  (37, 2, 19), (1000, 50, 20)])
def test_bin_widths_are_round_and_at_most_twenty(maximum: float, width: float, bins: int) -> None:
    assert st.bin_width(maximum) == pytest.approx(width)
    assert len(st.histogram([0], maximum)) == bins


def test_histogram_matches_numpy(table: np.ndarray) -> None:
    totals = table.sum(axis=1)
    totals[0] = 12.0  # the maximum lands in the last bin, as numpy's last bin is closed too
    found = st.histogram(totals.tolist(), 12)
    edges = [b.low for b in found] + [found[-1].high]
    counts, _ = np.histogram(totals, bins=edges)
    assert [b.count for b in found] == counts.tolist()
    assert sum(b.count for b in found) == len(totals)
    assert found[0].low == 0 and found[-1].high == 12
