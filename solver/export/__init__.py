"""Exports of problems and their variants to other systems (Moodle XML)."""
