// The editor camera's math: view round trip, orbit keeping its pivot, framing, fly movement.
#include "CameraController.h"
#include "ScreenProjection.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

using namespace lucent;

namespace {
bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f)
{
    return glm::length(a - b) < eps;
}

RenderCamera lookAtCamera(glm::vec3 eye, glm::vec3 target)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    c.yfov = 0.8f;
    return c;
}
} // namespace

class CameraControllerTest : public QObject
{
    Q_OBJECT
private slots:
    void takesPositionAndDirectionFromView()
    {
        CameraController cam;
        const glm::vec3 eye(3, 2, 5), target(0, 0.5f, 0);
        cam.setCamera(lookAtCamera(eye, target), 2.0f);
        QVERIFY(near(cam.position(), eye));
        QVERIFY(near(cam.forward(), glm::normalize(target - eye)));
        // Same view matrix back (lookAt has no roll either).
        glm::mat4 expected = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
        for (int c = 0; c < 4; ++c)
            QVERIFY(glm::length(cam.view()[c] - expected[c]) < 1e-4f);
    }

    void orbitKeepsPivotOnScreen()
    {
        CameraController cam;
        cam.setCamera(lookAtCamera({0, 1, 6}, {0, 1, 0}), 2.0f);
        // A pivot off the view axis: it must stay at the same pixel and distance.
        const glm::vec3 pivot(1.0f, 0.5f, 0.0f);
        auto pixelOf = [&](const glm::vec3& p) {
            ScreenProjection proj(cam.view(), cam.camera().projection(1.5f), QSizeF(900, 600));
            QPointF px;
            proj.project(p, &px);
            return px;
        };
        const QPointF before = pixelOf(pivot);
        const float distance = glm::length(cam.position() - pivot);
        cam.beginOrbit(pivot);
        cam.orbit(120.0f, -40.0f);
        const QPointF after = pixelOf(pivot);
        QVERIFY2(QLineF(before, after).length() < 0.01, "pivot moved on screen");
        QVERIFY(std::abs(glm::length(cam.position() - pivot) - distance) < 1e-4f);
        QVERIFY(!near(cam.position(), {0, 1, 6}, 0.1f)); // the camera did move
    }

    void pitchStopsShortOfVertical()
    {
        CameraController cam;
        cam.setCamera(lookAtCamera({0, 0, 5}, {0, 0, 0}), 1.0f);
        cam.look(0.0f, -100000.0f);
        QVERIFY(cam.pitch() < 1.5708f);
        QVERIFY(cam.forward().y > 0.99f);
        QVERIFY(std::isfinite(cam.view()[0][0]));
    }

    void frameFitsSphere()
    {
        CameraController cam;
        cam.setCamera(lookAtCamera({0, 0, 5}, {0, 0, -1}), 1.0f);
        const glm::vec3 center(10, 2, -3);
        cam.frame(center, 2.0f);
        QVERIFY(near(cam.focusPoint(), center, 1e-3f));
        // The sphere touches the top and bottom of the view: distance * sin(fov/2) = radius.
        const float d = glm::length(cam.position() - center);
        QVERIFY(std::abs(d * std::sin(0.4f) - 2.0f) < 1e-3f);
    }

    void flyMovesWithHeldKeysAndShift()
    {
        CameraController cam;
        cam.setCamera(lookAtCamera({0, 0, 0}, {0, 0, -1}), 4.0f);
        const float speed = cam.moveSpeed();
        QVERIFY(!cam.advance(1.0f)); // nothing held
        cam.setHeld(CameraController::Forward, true);
        QVERIFY(cam.advance(0.5f));
        QVERIFY(near(cam.position(), {0, 0, -0.5f * speed}));
        cam.setHeld(CameraController::Forward, false);
        cam.setHeld(CameraController::Up, true);
        cam.setFast(true);
        QVERIFY(cam.advance(0.25f));
        QVERIFY(near(cam.position(), {0, speed * 4.0f * 0.25f, -0.5f * speed}));
        cam.releaseAll();
        QVERIFY(!cam.isMoving());
    }

    void dollyApproachesFocus()
    {
        CameraController cam;
        cam.setCamera(lookAtCamera({0, 0, 10}, {0, 0, 0}), 10.0f);
        cam.beginOrbit({0, 0, 0});
        const float before = cam.focusDistance();
        cam.dolly(2.0f);
        QVERIFY(cam.focusDistance() < before);
        QVERIFY(near(cam.focusPoint(), {0, 0, 0}, 1e-3f)); // still aimed at the same point
        cam.dolly(-2.0f);
        QVERIFY(std::abs(cam.focusDistance() - before) < 1e-3f);
    }
};

QTEST_GUILESS_MAIN(CameraControllerTest)
#include "CameraControllerTest.moc"
