# tests/core: one suite per core tool.
