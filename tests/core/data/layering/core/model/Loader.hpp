#pragma once

#include "core/base/Limits.hpp"
