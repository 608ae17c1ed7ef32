// Fixture: reference may not use verification.
#include <shockbench/verification/run/case_run.hpp>
