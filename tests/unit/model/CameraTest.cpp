// Cameras (core/model/Camera.hpp): the standard views in patient coordinates.
#include <gtest/gtest.h>

#include "core/model/Camera.hpp"

using namespace ves;

TEST(Camera, AnteriorViewLooksAtThePatientsFront)
{
    const Camera c = standardViewCamera(StandardView::Anterior, {0, 0, 0}, 100);
    EXPECT_GT(c.positionMm().y, 0.0); // in front (anterior = +y)
    EXPECT_NEAR(c.up().z, 1.0, 1e-12);
    // Patient's right (+x) appears on the image's left.
    EXPECT_NEAR(c.right().x, -1.0, 1e-12);
    const Camera left = standardViewCamera(StandardView::Left, {0, 0, 0}, 100);
    EXPECT_LT(left.positionMm().x, 0.0);
    const Camera sup = standardViewCamera(StandardView::Superior, {0, 0, 0}, 100);
    EXPECT_GT(sup.positionMm().z, 0.0);
}
