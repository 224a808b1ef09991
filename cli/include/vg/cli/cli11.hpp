#pragma once
// CLI11, with GCC 12's false "potential null pointer dereference" inside its inline string
// helpers silenced (it is not in our code; -Werror would stop the build).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop
