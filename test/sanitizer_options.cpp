// SPDX-License-Identifier: GPL-3.0-or-later
// Linked into every test executable of a -DFLOWREP_SANITIZE=... build: the default
// sanitizer options, so that ctest and a test run by hand behave the same.
// The environment (ASAN_OPTIONS / UBSAN_OPTIONS) still overrides them.

extern "C" {

// Leaks are errors; a report aborts the test with a non-zero exit.
const char* __asan_default_options()
{
  return "detect_leaks=1:abort_on_error=1:strict_string_checks=1:"
         "detect_stack_use_after_return=1:check_initialization_order=1";
}

// UB aborts already (-fno-sanitize-recover=undefined); show where it happened.
const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

} // extern "C"
