// The torso's tube model, built once and shared by all painting threads: ribs and costal
// cartilages, clavicles, the digestive tract, psoas, ureters, vessels, airways, spinal canal and cord.
#include "core/phantom/PhantomTorso.hpp"

#include <algorithm>
#include <cmath>

namespace ves::phantom {

namespace {

Tube tube(std::initializer_list<TubeNode> nodes, float bulge = 0.0f, float bulgePeriodMm = 1.0f)
{
    return Tube{nodes, bulge, bulgePeriodMm};
}

Tube mirrored(Tube t)
{
    for (TubeNode& n : t.nodes)
        n.p.x = -n.p.x;
    return t;
}

Vec3 cageContour(float side, float angle, float z)
{
    return {side * cageHalfWidth(z) * std::cos(angle), cageCentreY(z) + cageHalfDepth(z) * std::sin(angle), z};
}

void buildRibs(Model& m)
{
    const float dropMm[12] = {25, 40, 50, 55, 60, 62, 65, 62, 58, 50, 30, 20};
    const float endDeg[12] = {62, 62, 62, 62, 62, 62, 62, 52, 45, 38, 5, -30};
    const float sternalZ[7] = {195, 172, 150, 130, 108, 84, 60};
    for (const float side : {1.0f, -1.0f}) {
        for (int i = 0; i < 12; ++i) {
            const float zc = m.vertebraZ[static_cast<std::size_t>(i)];
            const float ys = spineY(zc), tpY = canalCentreY(zc) - 8.0f;
            const float r = i == 0 ? 5.5f : (i >= 10 ? 4.5f : kRibRadiusMm);
            Tube rib;
            rib.nodes.push_back(
                {{side * (vertebralHalfWidth(zc) - 1.0f), ys - 0.4f * vertebralHalfDepth(zc), zc + 8}, r});
            rib.nodes.push_back({{side * 30.0f, tpY, zc + 3}, r});
            const float z0 = zc + 2.0f, a0 = -std::acos(std::min(0.9f, 44.0f / cageHalfWidth(z0))),
                        a1 = endDeg[i] * kDegree;
            for (int n = 0; n <= 16; ++n) {
                const float t = static_cast<float>(n) / 16.0f;
                rib.nodes.push_back({cageContour(side, mix(a0, a1, t), z0 - dropMm[i] * std::pow(t, 1.3f)), r});
            }
            (side > 0 ? m.ribsRight : m.ribsLeft).push_back(rib);
            if (i >= 10)
                continue; // floating ribs
            // Costal cartilage: ribs 1-7 to the sternum, 8-10 up to the cartilage above.
            const float zEnd = z0 - dropMm[i];
            const float zTo = i < 7 ? sternalZ[i] : 52.0f - 8.0f * static_cast<float>(i - 7);
            const float aTo = (i < 7 ? 84.0f : 78.0f - 4.0f * static_cast<float>(i - 7)) * kDegree;
            Tube cartilage;
            for (int n = 0; n <= 8; ++n) {
                const float t = static_cast<float>(n) / 8.0f;
                cartilage.nodes.push_back(
                    {cageContour(side, mix(a1, aTo, t), mix(zEnd, zTo, t)), i == 0 ? 6.0f : 4.5f});
            }
            m.cartilages.push_back(cartilage);
        }
    }
}

void buildSmallIntestine(Model& m)
{
    // Duodenum: a C around the pancreatic head, then across the aorta to the duodenojejunal flexure.
    Tube path = tube({{{22, 44, -48}, 11},
                      {{44, 32, -56}, 12},
                      {{60, 12, -66}, 12},
                      {{54, 10, -88}, 12},
                      {{20, 24, -98}, 12},
                      {{-12, 26, -92}, 11},
                      {{-30, 30, -76}, 11}});
    // Jejunum and ileum: four levels of loops meandering front to back, ending at the caecum.
    for (int level = 0; level < 4; ++level) {
        const float fl = static_cast<float>(level), z = -92.0f - 24.0f * fl;
        for (int n = 0; n <= 30; ++n) {
            const float t = static_cast<float>(n) / 30.0f;
            const float x = level % 2 == 0 ? mix(-58, 58, t) : mix(58, -58, t);
            path.nodes.push_back({{x, 34.0f + 18.0f * std::sin(2.0f * kPi * (x + 12.0f * fl) / 48.0f),
                                   z + 2.0f * std::sin(x / 17.0f + fl)},
                                  10.5f});
        }
    }
    // Terminal ileum: across the lower pelvis to the caecum in the right iliac fossa.
    for (const Vec3 p : {Vec3(-30, 8, -176), Vec3(20, 6, -176), Vec3(50, 10, -162), Vec3(62, 16, -150)})
        path.nodes.push_back({p, 10.5f});
    m.smallIntestine = {path};
}

} // namespace

Model buildModel()
{
    Model m;
    for (int i = 0; i < 12; ++i)
        m.vertebraZ.push_back(228.0f - 20.0f * static_cast<float>(i));
    for (int i = 0; i < 5; ++i)
        m.vertebraZ.push_back(-17.0f - 30.0f * static_cast<float>(i));
    buildRibs(m);
    buildSmallIntestine(m);

    const float ys = sternumY(200.0f);
    const Tube clavicle = tube({{{18, ys + 2, 201}, 7.5f},
                                {{48, ys + 14, 207}, 7},
                                {{82, ys + 8, 214}, 6.5f},
                                {{112, ys - 15, 220}, 6.5f},
                                {{134, ys - 45, 224}, 7.5f}});
    m.clavicleRight = {clavicle};
    m.clavicleLeft = {mirrored(clavicle)};

    m.oesophagus = {tube({{{-3, -22, 250}, 8},
                          {{-4, -24, 200}, 8},
                          {{-2, -26, 160}, 7.5f},
                          {{2, -26, 110}, 8},
                          {{0, -22, 60}, 8},
                          {{-12, 0, 38}, 8},
                          {{-35, -5, 28}, 8.5f},
                          {{-50, -10, 27}, 9}})};
    m.stomach = {tube({{{-70, -25, 42}, 28},
                       {{-78, 0, 15}, 33},
                       {{-68, 22, -20}, 30},
                       {{-28, 50, -38}, 19},
                       {{2, 50, -42}, 13},
                       {{22, 44, -48}, 11}})};
    m.colon = {tube({{{82, 12, -152}, 24},
                     {{88, 4, -125}, 22},
                     {{92, 0, -95}, 20},
                     {{88, 8, -72}, 19},
                     {{72, 30, -66}, 18},
                     {{38, 50, -78}, 17},
                     {{0, 52, -85}, 16},
                     {{-36, 48, -78}, 16},
                     {{-66, 32, -58}, 16},
                     {{-85, 15, -30}, 16},
                     {{-98, -8, -55}, 15},
                     {{-100, -12, -95}, 15},
                     {{-95, -6, -130}, 15},
                     {{-74, 14, -150}, 14},
                     {{-40, 28, -162}, 13},
                     {{-12, 12, -160}, 13},
                     {{2, -12, -168}, 14}},
                    0.12f, 26.0f)};
    m.rectum = {tube(
        {{{2, -12, -168}, 14}, {{0, -18, -190}, 18}, {{0, -16, -215}, 17}, {{0, -6, -238}, 12}, {{0, 5, -255}, 9}})};
    m.pancreas = {tube({{{40, 5, -50}, 15},
                        {{22, 22, -42}, 12},
                        {{-5, 26, -36}, 11},
                        {{-35, 18, -30}, 10},
                        {{-62, 0, -24}, 9},
                        {{-82, -18, -16}, 8}})};
    const Tube psoas = tube({{{30, -28, -10}, 8},
                             {{36, -24, -40}, 13},
                             {{42, -18, -75}, 18},
                             {{50, -10, -110}, 21},
                             {{60, 0, -140}, 20},
                             {{72, 12, -170}, 16},
                             {{78, 32, -200}, 15},
                             {{80, 50, -230}, 13},
                             {{82, 58, -250}, 12}});
    m.psoas = {psoas, mirrored(psoas)};
    const Tube ureter = tube({{{50, -22, -56}, 3.5f},
                              {{44, -14, -80}, 3.5f},
                              {{40, -10, -112}, 3.5f},
                              {{46, -6, -148}, 3.5f},
                              {{52, -8, -178}, 3.5f},
                              {{42, 4, -198}, 3.5f},
                              {{22, 18, -212}, 3.5f}});
    Tube leftUreter = mirrored(ureter);
    leftUreter.nodes.front().p = {-50, -20, -42};
    m.ureters = {ureter, leftUreter};

    m.aorta = {tube({{{0, 15, 100}, 13},
                     {{8, 18, 128}, 15},
                     {{6, 20, 152}, 14},
                     {{-12, 10, 171}, 13},
                     {{-28, -10, 168}, 12},
                     {{-30, -28, 155}, 11},
                     {{-30, -31, 138}, 11},
                     {{-28, -30, 90}, 11},
                     {{-22, -24, 40}, 10.5f},
                     {{-14, -14, 0}, 10},
                     {{-10, 2, -40}, 10},
                     {{-8, 7, -70}, 9.5f},
                     {{-8, 9, -100}, 9}})};
    m.iliacArteries = {tube({{{-8, 9, -100}, 8},
                             {{18, 4, -122}, 7},
                             {{40, 0, -145}, 6.5f},
                             {{52, 14, -175}, 6},
                             {{64, 38, -208}, 6},
                             {{68, 54, -240}, 6},
                             {{69, 58, -250}, 6}}),
                       tube({{{-8, 9, -100}, 8},
                             {{-32, 4, -122}, 7},
                             {{-48, 0, -145}, 6.5f},
                             {{-58, 14, -175}, 6},
                             {{-66, 38, -208}, 6},
                             {{-70, 54, -240}, 6},
                             {{-71, 58, -250}, 6}})};
    m.pulmonaryArteries = {tube({{{-12, 42, 100}, 13}, {{-18, 32, 122}, 13}, {{-15, 12, 136}, 12}}),
                           tube({{{-15, 12, 136}, 11}, {{5, -2, 128}, 10}, {{30, -8, 118}, 9.5f}, {{55, -12, 112}, 8}}),
                           tube({{{55, -12, 112}, 6}, {{72, -5, 165}, 5}, {{76, 0, 195}, 3.5f}}),
                           tube({{{55, -12, 112}, 6}, {{82, 32, 98}, 5}, {{98, 50, 82}, 3.5f}}),
                           tube({{{55, -12, 112}, 7}, {{70, -32, 78}, 5.5f}, {{82, -55, 35}, 4}}),
                           tube({{{-15, 12, 136}, 11}, {{-35, -2, 145}, 10}, {{-55, -12, 138}, 8}}),
                           tube({{{-55, -12, 138}, 6}, {{-70, -5, 180}, 5}, {{-72, 5, 208}, 3.5f}}),
                           tube({{{-55, -12, 138}, 5.5f}, {{-82, 25, 108}, 4.5f}, {{-96, 40, 92}, 3.5f}}),
                           tube({{{-55, -12, 138}, 7}, {{-70, -35, 85}, 5.5f}, {{-82, -56, 40}, 4}})};
    m.superiorVenaCava = {tube({{{30, 6, 212}, 10}, {{31, 10, 170}, 11}, {{31, 12, 125}, 11}, {{28, 8, 100}, 11}}),
                          tube({{{-60, 8, 214}, 7}, {{-25, 20, 213}, 8}, {{5, 20, 212}, 9}, {{30, 6, 212}, 10}}),
                          tube({{{55, -2, 245}, 8}, {{40, 2, 225}, 9}, {{30, 6, 212}, 10}})};
    m.inferiorVenaCava = {tube({{{20, 2, -105}, 11},
                                {{22, 0, -60}, 12},
                                {{24, -4, -20}, 13},
                                {{25, -6, 15}, 14},
                                {{27, -4, 45}, 14},
                                {{22, 2, 70}, 13}})};
    m.airways = {tube({{{0, 0, 250}, 9.5f}, {{0, -4, 200}, 9.5f}, {{0, -12, 148}, 9}}),
                 tube({{{0, -12, 148}, 8}, {{22, -18, 138}, 7}, {{42, -24, 126}, 6.5f}}),
                 tube({{{42, -24, 126}, 5}, {{62, -20, 158}, 4}, {{70, -14, 185}, 3}}),
                 tube({{{42, -24, 126}, 6}, {{52, -28, 105}, 5.5f}}),
                 tube({{{52, -28, 105}, 4.5f}, {{72, 10, 95}, 3.5f}}),
                 tube({{{52, -28, 105}, 5}, {{68, -40, 70}, 4}, {{78, -50, 40}, 3}}),
                 tube({{{0, -12, 148}, 8}, {{-26, -14, 137}, 7}, {{-48, -18, 124}, 6.5f}}),
                 tube({{{-48, -18, 124}, 5}, {{-64, -14, 160}, 4}, {{-70, -6, 188}, 3}}),
                 tube({{{-48, -18, 124}, 4.5f}, {{-76, 10, 104}, 3.5f}}),
                 tube({{{-48, -18, 124}, 5.5f}, {{-66, -40, 80}, 4}, {{-78, -52, 45}, 3}})};
    Tube canal, cord;
    for (float z = 250.0f; z >= -160.0f; z -= 10.0f) {
        canal.nodes.push_back({{0, canalCentreY(z), z}, canalRadius(z) - 0.5f});
        if (z >= -20.0f)
            cord.nodes.push_back({{0, canalCentreY(z), z}, mix(2.5f, 5.0f, smoothstep(-20, 20, z))});
    }
    m.spinalCanal = {canal};
    m.spinalCord = {cord};
    return m;
}

} // namespace ves::phantom
