#pragma once
// The effective anatomy description of loaded data (vesalius-render --anatomy-out): the data set's
// description (from an anatomy XML, a TotalSegmentator class list with its table texts, a Slicer
// segmentation or the phantom) with each present structure's colour, opacity and state as the scene
// has them (after a session and command-line edits). Written with writeAnatomyXml it is a file in
// the format the app reads; loaded back as the anatomy of the same data it gives the same captions,
// info, synonyms, colours and states.
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"

namespace ves {

// Labels without a segment in the scene (absent from the label map) keep what the description says.
Anatomy effectiveAnatomy(const Anatomy& anatomy, const Scene& scene);

} // namespace ves
