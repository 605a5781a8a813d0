// Default options of the sanitizer build (-DSEGMAN_SANITIZE=ON), compiled into every executable
// so that a test, a child process of a test and a protocol run all behave the same without any
// environment: the first report ends the process with a non-zero exit code, leaks included, and
// third-party leaks are suppressed from tools/sanitize/lsan.supp. Options given in ASAN_OPTIONS,
// UBSAN_OPTIONS or LSAN_OPTIONS are applied after these (e.g. log_path=..., as .ci/run does).
#ifndef SEGMAN_LSAN_SUPPRESSIONS
#error "SEGMAN_LSAN_SUPPRESSIONS: the path of tools/sanitize/lsan.supp"
#endif

extern "C" {
const char* __asan_default_options() { return "halt_on_error=1:detect_leaks=1:strict_string_checks=1"; }
const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
const char* __lsan_default_options() { return "print_suppressions=0:suppressions=" SEGMAN_LSAN_SUPPRESSIONS; }
}
