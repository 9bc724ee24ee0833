"""Personal sign-in tokens: made at random, stored only as hashes, each for one student or instructor."""

from __future__ import annotations

import hashlib
import secrets

STUDENT, INSTRUCTOR = "student", "instructor"
ROLES = (STUDENT, INSTRUCTOR)
TOKEN_BYTES = 24  # 192 random bits: a hash without salt or stretching cannot be reversed


def new_token() -> str:
    """A fresh token, URL-safe, for one personal link."""
    return secrets.token_urlsafe(TOKEN_BYTES)


def token_hash(token: str) -> str:
    """What the store keeps of a token (or a session id): its SHA-256, never the token."""
    return hashlib.sha256(token.encode("utf-8", "replace")).hexdigest()


def same(a: str, b: str) -> bool:
    """Compare secrets in constant time."""
    return secrets.compare_digest(a.encode("utf-8", "replace"), b.encode("utf-8", "replace"))
