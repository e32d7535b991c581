# Tests of btf::geometry: conversion round trips in double, and the shared float header run on PoCL
# against the double reference.
btfcut_add_gtest(test_geometry
  SOURCES coordinates_test.cpp onion_slices_test.cpp onion_slices_kernel_test.cpp
  LIBS btfcut::tools)
