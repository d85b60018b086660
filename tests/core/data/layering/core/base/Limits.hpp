#pragma once

constexpr int kCap = 32;
