"""Imperfect V2V communication: link model, fall-back to sensor-only CTG, reference loop."""
