// The two kinds of failure the CLI maps to exit codes (SPEC section 1): the
// public API's own exception classes, which the internals throw directly.
#pragma once

#include "smoothrt/errors.h"
