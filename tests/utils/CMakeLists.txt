# tests/utils: one suite per utility.
