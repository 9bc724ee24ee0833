"""One server process's LTI: the registration, the platform's services, and the scores going to its gradebook.

Scores wait in the server's database (server_lti_scores) until the LMS accepts them: a post that fails
stays there, and the retry loop sends it again, so a score is never lost to an LMS that was down.
"""

from __future__ import annotations

import asyncio
import contextlib
from datetime import datetime, timezone
from typing import Any

import requests
from pylti1p3.assignments_grades import AssignmentsGradesService
from pylti1p3.grade import Grade
from pylti1p3.service_connector import ServiceConnector
from starlette.background import BackgroundTask

from cvgrader.batch.gradebook import Gradebook, GradebookError
from cvgrader.io.course import LtiSettings
from cvgrader.server.gradebook import GRADEBOOK_FILE, gradebook_folder
from cvgrader.server.grader import ServedCourse
from cvgrader.server.lti.config import tool_conf
from cvgrader.server.settings import ServerSettings
from cvgrader.server.store import Store, counted_check

RETRY_SECONDS = 60  # how often waiting scores are sent again, and the gradebooks looked at for regrades
USER_KEY, LINEITEM_KEY, MEMBERS_KEY = "user:", "lineitem:", "members:"
SCORE_DIGITS = 6  # a score compared with what was sent: the same sum, whatever order it was added in


LMS_TIMEOUT_SECONDS = 20  # one request to the LMS; pylti1p3 sets none, and a hung LMS must not hold a thread


def patient_session() -> Any:
    """A requests session whose every request gives up after LMS_TIMEOUT_SECONDS."""
    class Session(requests.Session):
        def request(self, *args: Any, **kwargs: Any) -> Any:
            kwargs.setdefault("timeout", LMS_TIMEOUT_SECONDS)
            return super().request(*args, **kwargs)

    session = Session()
    session.headers["User-Agent"] = "cvgrader-lti"
    return session


class LtiService:
    """The LTI state of one server process: made by the app when the course config has [lti]."""

    def __init__(self, *, lti: LtiSettings, settings: ServerSettings, bank: ServedCourse, store: Store,
                 requests_session: Any = None, retry_seconds: float = RETRY_SECONDS):
        self.lti = lti
        self.settings = settings
        self.bank = bank
        self.store = store
        self.conf = tool_conf(lti)
        self.requests_session = requests_session if requests_session is not None else patient_session()
        self.retry_seconds = retry_seconds
        self._loop_task: asyncio.Task[Any] | None = None

    # --- what launches teach the tool ---------------------------------------------------------

    def remember_launch(self, body: dict[str, Any], *, student: str | None, assignment: str | None,
                        exercise: str | None = None) -> None:
        """The student's LMS user id, the assignment's line item and the course's roster address, for later posts.
        An item placed for one exercise opens it; the scores go to the whole assignment's item."""
        if student is not None:
            self.store.lti_put(USER_KEY + student, body.get("sub"))
        ags = body.get("https://purl.imsglobal.org/spec/lti-ags/claim/endpoint") or {}
        if assignment is not None and not exercise and ags.get("lineitem"):
            self.store.lti_put(LINEITEM_KEY + assignment, {"lineitem": ags["lineitem"], "scope": ags.get("scope", []),
                                                           "lineitems": ags.get("lineitems")})
        nrps = body.get("https://purl.imsglobal.org/spec/lti-nrps/claim/namesroleservice") or {}
        context = (body.get("https://purl.imsglobal.org/spec/lti/claim/context") or {}).get("id")
        if nrps.get("context_memberships_url") and context:
            self.store.lti_put(MEMBERS_KEY + str(context), nrps["context_memberships_url"])

    # --- scores ---------------------------------------------------------------------------------

    def live_score(self, student: str, assignment: str) -> tuple[float, float]:
        """The student's counted checks' total, less the late penalty of their newest counted check (as the
        batch gradebook takes it off), and the assignment's points."""
        chosen = self.bank.assignments[assignment]
        policy = self.bank.course.attempts.counts
        by_item: dict[str, list[Any]] = {}
        for check in self.store.checks(student, assignment):
            by_item.setdefault(check.exercise, []).append(check)
        total, latest = 0.0, ""
        for exercise in chosen.exercises:
            counted = counted_check(by_item.get(exercise.id, []), policy)
            if counted is not None:
                total += counted.score
                latest = max(latest, counted.checked_at)
        deadline = self.bank.course.deadline
        penalty = deadline.penalty(datetime.fromisoformat(latest)) if deadline and latest else 0.0
        return round(total * (1 - penalty), SCORE_DIGITS), float(sum(exercise.points for exercise in chosen.exercises))

    def score_changed(self, student: str, assignment: str) -> BackgroundTask | None:
        """A check finished: queue the student's new score; the task returned sends it once their page has gone."""
        score, max_score = self.live_score(student, assignment)
        if not self.store.queue_score(assignment, student, score, max_score):
            return None
        return BackgroundTask(self.post_waiting, assignment=assignment, student=student)

    def queue_gradebooks(self) -> int:
        """Queue every score a batch gradebook changed (after `update gradebook`, `regrade`, `review import`)."""
        queued = 0
        for assignment in self.bank.assignments:
            path = gradebook_folder(self.settings, assignment) / GRADEBOOK_FILE
            try:
                book = Gradebook.open(path, write=False, create=False)
            except (FileNotFoundError, GradebookError):
                continue
            with book:
                counted = book.counted("last")
            for student, attempt in counted.items():
                if attempt.status == "graded":
                    queued += self.store.queue_score(assignment, student, round(attempt.score, SCORE_DIGITS),
                                                     attempt.max_score, gradebook=True)
        return queued

    def post_waiting(self, *, assignment: str | None = None, student: str | None = None) -> tuple[int, int]:
        """Send the waiting scores (of one student, or all); returns (sent, still waiting)."""
        sent = failed = 0
        for row in self.store.lti_scores(assignment, waiting=True):
            if student is not None and row["student"] != student:
                continue
            error = self._post(row)
            self.store.score_posted(row["assignment"], row["student"], row["score"], error=error)
            sent, failed = (sent + 1, failed) if error is None else (sent, failed + 1)
        return sent, failed

    def sync(self) -> tuple[int, int]:
        """One round of the retry loop: the gradebooks' changes queued, then everything waiting sent."""
        self.queue_gradebooks()
        return self.post_waiting()

    def _post(self, row: dict[str, Any]) -> str | None:
        """Post one score to its line item; the reason it failed, or None."""
        user = self.store.lti_get(USER_KEY + row["student"])
        if user is None:
            return "no LMS user id yet: the student has not launched the tool, and no roster sync named them"
        service = self.store.lti_get(LINEITEM_KEY + row["assignment"])
        if service is None:
            return "no line item yet: no one has launched this assignment from the LMS"
        try:
            registration = self.conf.find_registration(self.lti.issuer)
            connector = ServiceConnector(registration, requests_session=self.requests_session)
            grade = (Grade().set_score_given(row["score"]).set_score_maximum(row["max_score"]).set_user_id(user)
                     .set_timestamp(datetime.now(timezone.utc).isoformat(timespec="milliseconds"))
                     .set_activity_progress("Submitted").set_grading_progress("FullyGraded"))
            AssignmentsGradesService(connector, service).put_grade(grade)
        except Exception as error:  # noqa: BLE001 - any failure leaves the score waiting, with its reason
            return f"{type(error).__name__}: {error}"[:500]
        return None

    # --- the retry loop -------------------------------------------------------------------------

    def start(self) -> None:
        async def loop() -> None:
            while True:
                await asyncio.sleep(self.retry_seconds)
                with contextlib.suppress(Exception):  # a failed round leaves its scores waiting for the next
                    await asyncio.to_thread(self.sync)
        self._loop_task = asyncio.get_running_loop().create_task(loop())

    async def stop(self) -> None:
        if self._loop_task is not None:
            self._loop_task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._loop_task
