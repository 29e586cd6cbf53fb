// SPDX-License-Identifier: MIT
// The host of the test suite's precompiled header (tests/CMakeLists.txt: aug_test_pch).
