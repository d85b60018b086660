#include "core/base/Limits.hpp"
#include "core/model/Loader.hpp"

#include "core/io/Project.hpp"
