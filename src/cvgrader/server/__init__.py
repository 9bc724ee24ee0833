"""The course server (`cvgrade serve`): students answer in the browser and are graded where the key is."""

from cvgrader.server.app import create_app
from cvgrader.server.settings import ServerSettings

__all__ = ["ServerSettings", "create_app"]
