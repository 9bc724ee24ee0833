"""Questions answered by explanation: the spec's own options or model answer are the key."""

from __future__ import annotations

from cvgrader.engine.kinds.base import Params, kind


@kind(params=(), answer={})
def conceptual(params: Params) -> dict[str, object]:
    """No computation: every part is a choice or free text whose key is in the spec itself."""
    return {}
