#pragma once
// The name a window shows for a structure (hover, status bar): its caption in the caption
// language, or "Label N" (N the value in the label map) when the description lacks it; empty for
// segment 0, an index out of range or no data.
#include <string>

#include <QCoreApplication>
#include <QString>

#include "core/io/Dataset.hpp"
#include "core/model/Scene.hpp"

namespace ves {

inline QString segmentCaption(const Dataset* data, const Scene& scene, int segment, const std::string& language)
{
    if (!data || segment <= 0 || static_cast<std::size_t>(segment) >= scene.segments.size())
        return {};
    const std::int64_t value = scene.segments[static_cast<std::size_t>(segment)].labelValue;
    const AnatomyLabel* label = data->anatomy.findLabel(value);
    return label ? QString::fromStdString(localized(label->caption, language))
                 : QCoreApplication::translate("ves::SegmentCaption", "Label %1").arg(value);
}

} // namespace ves
