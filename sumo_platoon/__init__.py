"""sumo-platoon: hybrid, CTG and CS platoons of CAVs driven inside SUMO."""

__version__ = "0.1.0"

import logging as _logging

# the library logs to "sumo_platoon.*"; silent unless the application configures logging
_logging.getLogger(__name__).addHandler(_logging.NullHandler())
