// Fixture: beta uses alpha, closing a cycle.
#include "alpha/a.hpp"
