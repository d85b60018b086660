#pragma once

#include "core/base/Limits.hpp"

struct Project {};
