"""Talking to other tools: the system as an SSP package (ssp) and as one FMU (container)."""
