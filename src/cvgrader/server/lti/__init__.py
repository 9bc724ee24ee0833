"""LTI 1.3 Advantage for the course server: launch from Canvas or Moodle, deep linking, roster (NRPS), grades (AGS)."""
