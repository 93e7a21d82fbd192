// Checks that CLI11 runs on an option's text before converting it, with messages in the
// project's form: CLI11 writes the option first, the check adds "got VALUE, allowed RANGE".
// (CLI::NonNegativeNumber would print its upper bound, DBL_MAX, in full.)
#pragma once

#include <CLI/CLI.hpp>

namespace skylink::cli {

// Digits only: "--seed: got -1, allowed a whole number >= 0". A negative value would
// otherwise wrap around to a huge unsigned one.
CLI::Validator whole_number();

}  // namespace skylink::cli
