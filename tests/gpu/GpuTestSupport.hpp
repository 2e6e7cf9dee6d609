#pragma once
// Shared by the GPU tests: one headless context per test binary, and standard-view cameras.
#include "../unit/ViewCamera.hpp"
#include "core/io/Dataset.hpp"
#include "tools/EglContext.hpp"

namespace ves {

// Created on first use and kept for the whole test binary (creating EGL contexts is slow).
inline EglContext& context()
{
    static EglContext instance;
    return instance;
}

} // namespace ves
