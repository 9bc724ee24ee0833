"""pylti1p3's abstract request, cookie, session store and redirect, made for Starlette and the server's database.

pylti1p3 keeps a login's state in a cookie and its nonce in a session store; here the store is the
server's own database (so several server processes share it), and a nonce is taken when checked,
so an id_token cannot be replayed.
"""

from __future__ import annotations

from typing import Any

from pylti1p3.cookie import CookieService
from pylti1p3.exception import LtiException
from pylti1p3.launch_data_storage.base import LaunchDataStorage
from pylti1p3.message_launch import MessageLaunch
from pylti1p3.oidc_login import OIDCLogin
from pylti1p3.redirect import Redirect
from pylti1p3.request import Request as LtiRequest
from pylti1p3.session import SessionService
from starlette.requests import Request
from starlette.responses import HTMLResponse, RedirectResponse, Response

from cvgrader.server.store import Store

STATE_SECONDS = 5 * 60  # a login's state and nonce: the platform answers within seconds
LAUNCH_SECONDS = 60 * 60  # a deep-linking launch, while the instructor chooses what to place


class StarletteLtiRequest(LtiRequest):
    """A request's parameters (query for the login's GET, form for its POST and for the launch) and cookies."""

    def __init__(self, request: Request, params: dict[str, str]):
        self._request = request
        self._params = params

    @property
    def session(self) -> Any:
        return None  # the store below takes the session's place

    def is_secure(self) -> bool:
        return self._request.url.scheme == "https"

    def get_param(self, key: str) -> Any:
        return self._params.get(key)

    def get_cookie(self, key: str) -> str | None:
        return self._request.cookies.get(key)


class StarletteCookies(CookieService):
    """The login's state cookie: set on the redirect, read on the launch. Over TLS it is SameSite=None, because
    the launch is a form the LMS's page posts, and a Lax cookie would stay behind."""

    def __init__(self, request: StarletteLtiRequest):
        self._request = request
        self._to_set: dict[str, tuple[str, int | None]] = {}

    def _name(self, key: str) -> str:
        return f"{self._cookie_prefix}-{key}"

    def get_cookie(self, name: str) -> str | None:
        return self._request.get_cookie(self._name(name))

    def set_cookie(self, name: str, value: str | int, exp: int | None = 3600) -> None:
        self._to_set[self._name(name)] = (str(value), exp)

    def update(self, response: Response) -> Response:
        secure = self._request.is_secure()
        for name, (value, exp) in self._to_set.items():
            response.set_cookie(name, value, max_age=exp, path="/", httponly=True, secure=secure,
                                samesite="none" if secure else "lax")
        return response


class StoreStorage(LaunchDataStorage[Any]):
    """pylti1p3's launch data, states and nonces in the server's database, each with its expiry."""

    def __init__(self, store: Store):
        super().__init__()
        self._store = store

    def get_session_cookie_name(self) -> str | None:
        return None  # keys are random and single-use; the state cookie binds the browser

    def can_set_keys_expiration(self) -> bool:
        return True

    def get_value(self, key: str) -> Any:
        return self._store.lti_get(self._prepare_key(key))

    def set_value(self, key: str, value: Any, exp: int | None = None) -> None:
        self._store.lti_put(self._prepare_key(key), value, seconds=exp if exp is not None else LAUNCH_SECONDS)

    def check_value(self, key: str) -> bool:
        # Only nonces are checked this way: one launch each, so a replayed id_token finds none.
        return self._store.lti_get(self._prepare_key(key), take=True) is not None


class StoreSession(SessionService):
    _launch_data_lifetime = LAUNCH_SECONDS

    def __init__(self, request: StarletteLtiRequest, store: Store):
        self.data_storage = StoreStorage(store)
        self.data_storage.set_request(request)


class StarletteRedirect(Redirect[Response]):
    def __init__(self, location: str, cookies: StarletteCookies):
        self._location = location
        self._cookies = cookies

    def do_redirect(self) -> Response:
        return self._cookies.update(RedirectResponse(self._location, status_code=302))

    def do_js_redirect(self) -> Response:
        return self.do_redirect()  # no script: the server's pages run none of their own inline

    def set_redirect_url(self, location: str) -> None:
        self._location = location

    def get_redirect_url(self) -> str:
        return self._location


class StarletteOIDCLogin(OIDCLogin):
    def __init__(self, request: StarletteLtiRequest, tool_config: Any, store: Store):
        super().__init__(request, tool_config, StoreSession(request, store), StarletteCookies(request))

    def get_redirect(self, url: str) -> StarletteRedirect:
        return StarletteRedirect(url, self._cookie_service)

    def get_response(self, html: str) -> Response:
        return HTMLResponse(html)


class StarletteMessageLaunch(MessageLaunch):
    def __init__(self, request: StarletteLtiRequest, tool_config: Any, store: Store, requests_session: Any = None):
        super().__init__(request, tool_config, StoreSession(request, store), StarletteCookies(request),
                         requests_session=requests_session)

    def _get_request_param(self, key: str) -> Any:
        return self._request.get_param(key)

    @classmethod
    def restore(cls, launch_id: str, request: StarletteLtiRequest, tool_config: Any, store: Store) -> Any:
        """A validated launch kept by its id (a deep-linking choice made after it); None when unknown or expired."""
        launch = cls(request, tool_config, store)
        data = launch.get_session_service().get_launch_data(launch_id) if launch_id else None
        if not data:
            return None
        return (launch.set_launch_id(launch_id).set_auto_validation(enable=False).set_jwt({"body": data})
                .set_restored().validate_registration())

    def check_audience(self) -> None:
        """pylti1p3 leaves aud unchecked when decoding; the registration's client must be the audience,
        and the authorized party when there are several."""
        body = self._get_jwt_body()
        audience = body.get("aud")
        audiences = audience if isinstance(audience, list) else [audience]
        client = self._registration.get_client_id() if self._registration else None
        if client not in audiences or (len(audiences) > 1 and body.get("azp") != client):
            raise LtiException("Wrong audience")
