"""Drivers that reproduce the seed papers' experiments (called by `gridnav experiment` and the report)."""
