"""Shared test set-up: a Hypothesis profile that suits SymPy on shared, noisy machines."""

from hypothesis import settings

# SymPy's first call of a kind of simplification is slow (caches warm up), and these machines are
# shared: a per-example deadline would fail on timing, not on behaviour. Derandomised so a CI
# failure reproduces on a developer's machine.
settings.register_profile("cvgrader", deadline=None, derandomize=True, max_examples=50)
settings.load_profile("cvgrader")
