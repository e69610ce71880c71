#pragma once
// Moved to util/threads.hpp (the mesh and geometry parts use it too); kept for existing includes.
#include "baryviz/util/threads.hpp"
