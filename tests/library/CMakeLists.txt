# tests/library: one suite per library area.
