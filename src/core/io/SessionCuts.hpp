#pragma once
// The "cuts" object of a session file (core/io/SessionFile): cut planes, crop box, cap face and
// window (core/model/Cuts.hpp). Used by SessionFile.cpp only.
#include <string>

#include <nlohmann/json.hpp>

#include "core/Error.hpp"
#include "core/model/Cuts.hpp"

namespace ves {

nlohmann::json cutsJson(const Cuts& cuts);
// The cuts of `object`, the fields it lacks taken from `fallback`. Throws LoadError
// ("SOURCE: "cuts.KEY" problem") for a value of the wrong type or out of range and for cuts that
// cannot be rendered (invalidReason); unknown keys are warned about in `diagnostics`.
Cuts readCutsJson(const nlohmann::json& object, const Cuts& fallback, const std::string& sourceName,
                  Diagnostics& diagnostics);

} // namespace ves
