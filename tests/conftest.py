"""The suite's root: pytest puts this folder on ``sys.path``, so that tests in any sub-folder
import the shared helpers that live here (``_pins``)."""
