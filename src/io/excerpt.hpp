// Input quoted back in a message: on one line, and cut to a few dozen characters.
#pragma once

// excerpt() is declared in the public footing/scenario.hpp: the command line quotes its options'
// values with it too.
#include "footing/scenario.hpp"
