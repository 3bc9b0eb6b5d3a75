#pragma once
// Fixture for check_includes.py: util includes from cube, above it.
#include "cube/cube.h"
#include "util/error.h"
