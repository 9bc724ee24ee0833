"""The tool's side of an LTI registration: pylti1p3's tool config from the course's [lti], the tool's keys
(JWKS), and what a Canvas developer key and Moodle's external tool form are given."""

from __future__ import annotations

import json
from typing import Any

from cvgrader.core.errors import CvgraderError
from cvgrader.io.course import CourseConfigError, LtiSettings

JWKS_PATH = "/.well-known/jwks.json"
LOGIN_PATH = "/lti/login"
LAUNCH_PATH = "/lti/launch"
DEEP_LINK_PATH = "/lti/deep-link"
# What the tool asks of the platform: grades (line items and scores) and the class list.
SCOPES = ("https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
          "https://purl.imsglobal.org/spec/lti-ags/scope/result.readonly",
          "https://purl.imsglobal.org/spec/lti-ags/scope/score",
          "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly")
# Canvas puts these in every launch; they carry the ids a roster's canvas_id and username columns hold.
CANVAS_CUSTOM_FIELDS = {"canvas_user_id": "$Canvas.user.id", "username": "$Canvas.user.loginId"}


class LtiConfigError(CvgraderError, ValueError):
    """An [lti] section whose key file cannot be used; str() says what to do."""


def private_key(lti: LtiSettings) -> str:
    if lti.private_key_file is None:
        raise LtiConfigError("the course config has no [lti] section")
    try:
        text = lti.private_key_file.read_text(encoding="utf-8")
    except OSError as error:
        raise LtiConfigError(f"lti.private_key_file: cannot read {lti.private_key_file}: {error.strerror}; make one "
                             "with: openssl genrsa -out lti-private.pem 2048") from None
    if "PRIVATE KEY" not in text:
        raise LtiConfigError(f"lti.private_key_file: {lti.private_key_file} is not a PEM private key")
    return text


def public_key(private_pem: str) -> str:
    from cryptography.hazmat.primitives import serialization  # lazy: only an LTI course needs it

    key = serialization.load_pem_private_key(private_pem.encode(), password=None)
    return key.public_key().public_bytes(serialization.Encoding.PEM,
                                         serialization.PublicFormat.SubjectPublicKeyInfo).decode()


def tool_conf(lti: LtiSettings) -> Any:
    """pylti1p3's ToolConfDict for the one registration the course config names."""
    from pylti1p3.tool_config import ToolConfDict  # lazy: only an LTI course needs it

    if not lti.enabled:
        raise CourseConfigError("the course config has no [lti] section")
    conf = ToolConfDict({lti.issuer: [{
        "default": True, "client_id": lti.client_id, "auth_login_url": lti.auth_login_url,
        "auth_token_url": lti.auth_token_url, "key_set_url": lti.key_set_url, "key_set": None,
        "deployment_ids": list(lti.deployment_ids)}]})
    secret = private_key(lti)
    conf.set_private_key(lti.issuer, secret, client_id=lti.client_id)
    conf.set_public_key(lti.issuer, public_key(secret), client_id=lti.client_id)
    return conf


def jwks(lti: LtiSettings) -> dict[str, Any]:
    """The tool's public key as a JSON Web Key Set (with the kid pylti1p3 signs with)."""
    return tool_conf(lti).get_jwks()


def canvas_developer_key(base_url: str, *, title: str = "cvgrader") -> dict[str, Any]:
    """The JSON for Canvas's Developer Keys → + LTI Key → Method: Paste JSON."""
    base = base_url.rstrip("/")
    domain = base.split("://", 1)[-1].split("/", 1)[0]
    return {
        "title": title,
        "description": "Computer-vision exercises graded where the key is; scores return to the gradebook.",
        "oidc_initiation_url": base + LOGIN_PATH,
        "target_link_uri": base + LAUNCH_PATH,
        "public_jwk_url": base + JWKS_PATH,
        "scopes": list(SCOPES),
        "extensions": [{
            "domain": domain, "tool_id": "cvgrader", "platform": "canvas.instructure.com", "privacy_level": "public",
            "settings": {"text": title, "placements": [
                {"placement": "assignment_selection", "message_type": "LtiDeepLinkingRequest",
                 "target_link_uri": base + LAUNCH_PATH},
                {"placement": "link_selection", "message_type": "LtiDeepLinkingRequest",
                 "target_link_uri": base + LAUNCH_PATH}]}}],
        "custom_fields": dict(CANVAS_CUSTOM_FIELDS),
    }


def moodle_tool_form(base_url: str, *, title: str = "cvgrader") -> dict[str, str]:
    """The values of Moodle's Site administration → Plugins → External tool → Manage tools → configure a tool
    manually, by the form's own labels."""
    base = base_url.rstrip("/")
    return {
        "Tool name": title,
        "Tool URL": base + LAUNCH_PATH,
        "LTI version": "LTI 1.3",
        "Public key type": "Keyset URL",
        "Public keyset": base + JWKS_PATH,
        "Initiate login URL": base + LOGIN_PATH,
        "Redirection URI(s)": base + LAUNCH_PATH,
        "Default launch container": "New window",
        "Supports Deep Linking (Content-Item Message)": "yes",
        "Content Selection URL": base + LAUNCH_PATH,
        "IMS LTI Assignment and Grade Services": "Use this service for grade sync and column management",
        "IMS LTI Names and Role Provisioning": "Use this service to retrieve members' information as per privacy settings",
        "Share launcher's name with tool": "Always",
        "Share launcher's email with tool": "Always",
    }


def tool_configuration_text(base_url: str) -> str:
    """What `cvgrade serve lti-config` prints: Canvas's JSON, then Moodle's form, field by field."""
    moodle = moodle_tool_form(base_url)
    width = max(len(label) for label in moodle)
    return ("# Canvas: Admin → Developer Keys → + Developer Key → + LTI Key → Method: Paste JSON\n"
            + json.dumps(canvas_developer_key(base_url), indent=2) + "\n\n"
            "# Moodle: Site administration → Plugins → Activity modules → External tool → Manage tools →\n"
            "#         configure a tool manually\n"
            + "".join(f"{label:<{width}}  {value}\n" for label, value in moodle.items()))
