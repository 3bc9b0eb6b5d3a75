#pragma once
// Fixture for check_includes.py: a core folder that is not in the data-flow order.
