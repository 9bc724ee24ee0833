"""The LTI commands as an instructor runs them: lti-config's printout, roster --from-lms, and a clear [lti] error."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner
from lti_platform import Platform, Running, new_key, write_lti_course

from cvgrader.cli import main
from cvgrader.io.course import CourseConfigError, load_course
from cvgrader.io.roster import read_roster


def test_lti_config_prints_canvas_json_and_moodles_form() -> None:
    result = CliRunner().invoke(main, ["serve", "lti-config", "--base-url", "https://grader.example.edu/"])
    assert result.exit_code == 0, result.output
    canvas_text, moodle_text = result.output.split("# Moodle:")
    canvas = json.loads(canvas_text[canvas_text.index("{"):])
    assert canvas["oidc_initiation_url"] == "https://grader.example.edu/lti/login"
    assert canvas["target_link_uri"] == "https://grader.example.edu/lti/launch"
    assert canvas["public_jwk_url"] == "https://grader.example.edu/.well-known/jwks.json"
    assert "https://purl.imsglobal.org/spec/lti-ags/scope/score" in canvas["scopes"]
    assert canvas["custom_fields"]["username"] == "$Canvas.user.loginId"
    lines = dict(line.split("  ", 1) for line in moodle_text.splitlines()[2:] if line.strip())
    assert lines["Public keyset"].strip() == "https://grader.example.edu/.well-known/jwks.json"
    assert lines["Initiate login URL"].strip() == "https://grader.example.edu/lti/login"
    assert lines["LTI version"].strip() == "LTI 1.3"


def test_lti_config_refuses_an_address_without_its_scheme() -> None:
    result = CliRunner().invoke(main, ["serve", "lti-config", "--base-url", "grader.example.edu"])
    assert result.exit_code == 2 and "give the full address" in result.output


def test_roster_from_lms_fills_the_roster_csv(tmp_path: Path) -> None:
    with Running(Platform()) as platform:
        config = write_lti_course(tmp_path / "course", platform, new_key(), students=1)
        platform.members[:] = [{"user_id": "u-ann", "name": "Ann Lee", "email": "ann@uni.example",
                                "ext_user_username": "alee", "roles": ["Learner"], "status": "Active"}]
        out = tmp_path / "roster.csv"
        result = CliRunner().invoke(main, ["serve", "roster", "--from-lms", "--out", str(out), "--config", str(config),
                                           "--db", str(tmp_path / "server.sqlite"), "--url",
                                           f"{platform.url}/memberships"])
        assert result.exit_code == 0, result.output
        assert result.output == f"{out}: 1 learner from the LMS, 1 new on the roster.\n"
        (entry,) = read_roster(out)
        assert (entry.student, entry.username, entry.email, entry.name) == ("alee", "alee", "ann@uni.example", "Ann Lee")
        # Without --url and before any launch, the command says what to do.
        result = CliRunner().invoke(main, ["serve", "roster", "--from-lms", "--out", str(out), "--config", str(config),
                                           "--db", str(tmp_path / "other.sqlite")])
        assert result.exit_code == 2 and "open the tool once from the course" in result.output


def test_an_lti_section_missing_a_setting_says_which(tmp_path: Path) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text('[lti]\nissuer = "https://canvas.instructure.com"\nclient_id = "1"\n')
    with pytest.raises(CourseConfigError, match="lti.auth_login_url: missing"):
        load_course(config)
    config.write_text('[lti]\nissuer = "i"\nclient_id = "1"\nauth_login_url = "a"\nauth_token_url = "t"\n'
                      'key_set_url = "k"\nprivate_key_file = "key.pem"\ncontexts = ["c"]\nmatch = "sid"\n')
    with pytest.raises(CourseConfigError, match="lti.match: expected one of canvas_id, username, email"):
        load_course(config)


@pytest.mark.slow
def test_lti_sync_sends_what_waits_and_exits_1_while_the_lms_refuses(tmp_path: Path) -> None:
    from cvgrader.server.store import Store

    with Running(Platform()) as platform:
        config = write_lti_course(tmp_path / "course", platform, new_key(), students=2)
        db = tmp_path / "server.sqlite"
        store = Store.open(str(db))
        try:
            store.lti_put("user:s01", "u-1")
            store.lti_put("lineitem:assignment-1", {"lineitem": platform.lineitem("assignment-1"),
                                                    "scope": ["https://purl.imsglobal.org/spec/lti-ags/scope/score"]})
            store.queue_score("assignment-1", "s01", 7.5, 60.0)
        finally:
            store.close()
        platform.refuse_scores = 1
        arguments = ["serve", "lti-sync", "--config", str(config), "--db", str(db)]
        refused = CliRunner().invoke(main, arguments)
        assert refused.exit_code == 1 and refused.output == "0 scores sent to the LMS; 1 still waiting.\n"
        sent = CliRunner().invoke(main, arguments)
        assert sent.exit_code == 0 and sent.output == "1 score sent to the LMS; 0 still waiting.\n"
        assert [(score["userId"], score["scoreGiven"], score["scoreMaximum"]) for score in platform.scores] == \
            [("u-1", 7.5, 60.0)]


@pytest.mark.slow
def test_serve_with_a_missing_tool_key_stops_with_what_to_do(tmp_path: Path) -> None:
    with Running(Platform()) as platform:
        config = write_lti_course(tmp_path / "course", platform, new_key(), students=1)
    (tmp_path / "course" / "tool-key.pem").unlink()
    result = CliRunner().invoke(main, ["serve", "--config", str(config), "--db", str(tmp_path / "server.sqlite")])
    assert result.exit_code == 2
    assert "lti.private_key_file: cannot read" in result.output and "openssl genrsa" in result.output
