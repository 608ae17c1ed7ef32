// Fixture: alpha uses beta.
#include "beta/b.hpp"
