#pragma once
// What vesalius-render's --lesson/--step and --pin do to the scene it renders.
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/io/Dataset.hpp"
#include "core/model/Scene.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

// --lesson NAME (a built-in id, or a file ending in .json) and --step K (from 1): the step applied
// to `scene` (the data's initial scene and the session, for a view of width / height `aspect`),
// its title, text and question printed; names the data lacks are warnings. Throws for a step
// beyond the lesson's last and for a lesson file that cannot be read.
void applyLessonOption(const std::string& lessonName, int stepNumber, double aspect, const Dataset& data, Scene& scene);

// --pin X,Y[:NOTE] (0..1 viewport points, 0,0 at the bottom left): a pin on the surface the frame's
// ID map shows there, after the scene's pins (as Shift + click in the window). Throws naming the
// point where the view shows nothing, and beyond kMaxPins.
void addPinOptions(const std::vector<std::pair<glm::dvec2, std::string>>& pins, const Dataset& data, const IdMap& map,
                   Scene& scene);

} // namespace ves
