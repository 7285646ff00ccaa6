// Every command must undo to the exact previous document state and redo to the exact next one;
// long random edit sessions must end where a replay of their effective commands ends.
#include "commands/CommandIds.h"
#include "commands/DeleteNodeCommand.h"
#include "commands/DuplicateNodeCommand.h"
#include "commands/EditCameraTrackCommand.h"
#include "commands/RenameNodeCommand.h"
#include "commands/RecordCameraPathCommand.h"
#include "commands/ReparentNodeCommand.h"
#include "commands/SetMaterialFactorCommand.h"
#include "commands/SetRenderSettingsCommand.h"
#include "commands/SetVoxelGridCommand.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"

#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <fstream>

#include <QSignalSpy>
#include <QTest>

#include <random>

using namespace lucent;

namespace {

NodeId findNode(const Scene& s, const std::string& name)
{
    for (const auto& [id, n] : s.nodes)
        if (n.name == name)
            return id;
    return kNoNode;
}

Transform someTransform(float k)
{
    Transform t;
    t.translation = glm::vec3(k, -2.0f * k, 0.5f);
    t.rotation = glm::normalize(glm::quat(1.0f, 0.1f * k, 0.2f, 0.0f));
    t.scale = glm::vec3(1.0f + 0.1f * k);
    return t;
}

/// One recorded edit in terms a replay can repeat.
struct Op
{
    enum Kind { Rename, Move, Reparent, Delete, Duplicate, Material } kind;
    NodeId node = 0, other = 0;
    int index = 0;
    float value = 0.0f;
    std::string name;
};

} // namespace

class CommandsTest : public QObject
{
    Q_OBJECT

    void checkRedoUndoRedo(Document& doc, QUndoCommand* cmd)
    {
        const Scene before = doc.scene();
        doc.undoStack()->push(cmd); // push runs redo()
        const Scene after = doc.scene();
        QVERIFY2(!(after == before), "the command changed nothing");
        doc.undoStack()->undo();
        QVERIFY2(doc.scene() == before, "undo did not restore the previous state exactly");
        doc.undoStack()->redo();
        QVERIFY2(doc.scene() == after, "redo did not restore the edited state exactly");
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == before);
    }

private slots:
    void renameUndoRedo()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        checkRedoUndoRedo(doc, new RenameNodeCommand(&doc, findNode(doc.scene(), "Blue box"), "Cube"));
    }

    void setTransformUndoRedo()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        checkRedoUndoRedo(doc, new SetTransformCommand(&doc, findNode(doc.scene(), "Gold sphere"), someTransform(3)));
    }

    void reparentUndoRedoKeepsWorldTransform()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        NodeId sphere = findNode(doc.scene(), "Gold sphere");
        NodeId room = findNode(doc.scene(), "Room");
        // Move the room so the reparented child must change its local transform.
        doc.undoStack()->push(new SetTransformCommand(&doc, room, someTransform(2)));
        glm::mat4 worldBefore = doc.scene().worldMatrix(sphere);
        checkRedoUndoRedo(doc, new ReparentNodeCommand(&doc, sphere, room, 0));
        doc.undoStack()->redo();
        QCOMPARE(doc.scene().node(sphere)->parent, room);
        QCOMPARE(doc.scene().node(room)->children.front(), sphere);
        glm::mat4 worldAfter = doc.scene().worldMatrix(sphere);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                QVERIFY2(std::abs(worldBefore[c][r] - worldAfter[c][r]) < 1e-4f, "world transform moved");
    }

    void reparentIntoOwnDescendantIsRefused()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        NodeId props = findNode(doc.scene(), "Props");
        NodeId sphere = findNode(doc.scene(), "Gold sphere");
        const Scene before = doc.scene();
        auto* cmd = new ReparentNodeCommand(&doc, props, sphere);
        QVERIFY(!cmd->isValid());
        doc.undoStack()->push(cmd);
        QVERIFY(doc.scene() == before);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void deleteUndoRedoRestoresSubtreeAndPosition()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        NodeId props = findNode(doc.scene(), "Props");
        doc.setSelectedNode(props);
        checkRedoUndoRedo(doc, new DeleteNodeCommand(&doc, props));
        QCOMPARE(doc.selectedNode(), props); // selection comes back with the node
        doc.undoStack()->redo();
        QCOMPARE(findNode(doc.scene(), "Gold sphere"), kNoNode);
        QCOMPARE(doc.selectedNode(), kNoNode);
    }

    void duplicateUndoRedoSharesMeshes()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        NodeId props = findNode(doc.scene(), "Props");
        std::size_t tris = doc.scene().worldTriangleCount();
        std::size_t meshes = doc.scene().meshes.size();
        checkRedoUndoRedo(doc, new DuplicateNodeCommand(&doc, props));
        doc.undoStack()->redo();
        QCOMPARE(doc.scene().meshes.size(), meshes);
        QVERIFY(doc.scene().worldTriangleCount() > tris);
        QVERIFY(findNode(doc.scene(), "Props (copy)") != kNoNode);
    }

    void materialFactorUndoRedo()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        checkRedoUndoRedo(doc, new SetMaterialFactorCommand(&doc, 4, MaterialFactor::Roughness, glm::vec4(0.9f)));
        checkRedoUndoRedo(doc, new SetMaterialFactorCommand(&doc, 1, MaterialFactor::BaseColor, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)));
    }

    void renderSettingsAreUndoableEditsSavedWithTheFile()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        QSignalSpy spy(&doc, &Document::renderSettingsChanged);
        RenderSettings s = doc.scene().editor.render;
        s.exposure = 2.0f;
        s.tonemapper = Tonemapper::Agx;
        s.ssao = true;
        checkRedoUndoRedo(doc, new SetRenderSettingsCommand(&doc, s));
        QCOMPARE(spy.count(), 4); // redo, undo, redo, undo
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, s));
        QVERIFY(doc.isModified()); // it is saved with the file: an edit
        QCOMPARE(doc.scene().editor.render, s);

        // Nothing to change: no step. The voxel grid is not this command's.
        const int steps = doc.undoStack()->count();
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, s));
        RenderSettings otherGrid = s;
        otherGrid.voxels.resolution = 256;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, otherGrid));
        QCOMPARE(doc.undoStack()->count(), steps);
        QCOMPARE(doc.scene().editor.render.voxels.resolution, 128);

        // One spin-box session on one field is one step; another field or session is another.
        const int session = nextInteractionId();
        for (int i = 1; i <= 10; ++i) {
            s.bloomStrength = 0.1f * float(i);
            doc.undoStack()->push(new SetRenderSettingsCommand(&doc, s, session));
        }
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        s.bloomThreshold = 3.0f;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, s, session));
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        s.bloomThreshold = 4.0f;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, s, nextInteractionId()));
        QCOMPARE(doc.undoStack()->count(), steps + 3);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().editor.render.bloomThreshold, 1.0f);
        QCOMPARE(doc.scene().editor.render.bloomStrength, 1.0f);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().editor.render.bloomStrength, RenderSettings{}.bloomStrength);
        // A session that ends where it began leaves no step.
        const int back = nextInteractionId();
        RenderSettings t = doc.scene().editor.render;
        const int before = doc.undoStack()->index();
        t.ssaoRadius = 2.0f;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, t, back));
        t.ssaoRadius = RenderSettings{}.ssaoRadius;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, t, back));
        QCOMPARE(doc.undoStack()->index(), before);
        QCOMPARE(doc.scene().editor.render, t);

        // Grid and settings edits interleaved undo exactly.
        const Scene start = doc.scene();
        VoxelGridSettings grid = doc.scene().editor.render.voxels;
        grid.bounces = 3;
        doc.undoStack()->push(new SetVoxelGridCommand(&doc, grid));
        t.vxgi = true;
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, t));
        QCOMPARE(doc.scene().editor.render.voxels.bounces, 3);
        QVERIFY(doc.scene().editor.render.vxgi);
        const Scene edited = doc.scene();
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == start);
        doc.undoStack()->redo();
        doc.undoStack()->redo();
        QVERIFY(doc.scene() == edited);

        // The render scale is a field of its own: a step named after it.
        RenderSettings scaled = doc.scene().editor.render;
        scaled.renderScale = 0.5f;
        QCOMPARE(SetRenderSettingsCommand::changedFields(doc.scene().editor.render, scaled), unsigned(RenderScale));
        const int beforeScale = doc.undoStack()->index();
        doc.undoStack()->push(new SetRenderSettingsCommand(&doc, scaled));
        QCOMPARE(doc.undoStack()->index(), beforeScale + 1);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Change render scale"));
        QCOMPARE(doc.scene().editor.render.renderScale, 0.5f);

        // Saved with the file, and back on open.
        QTemporaryDir dir;
        const std::string path = dir.filePath("settings.gltf").toStdString();
        QVERIFY(GltfExporter::save(doc.scene(), path).empty());
        ImportResult again = GltfImporter::load(path);
        QVERIFY2(again.ok, again.error.c_str());
        QCOMPARE(again.scene.editor.render, doc.scene().editor.render);
    }

    void dragMergesIntoOneStep()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        NodeId box = findNode(doc.scene(), "Blue box");
        const Transform original = doc.scene().node(box)->transform;
        int drag = nextInteractionId();
        for (int i = 1; i <= 50; ++i)
            doc.undoStack()->push(new SetTransformCommand(&doc, box, someTransform(float(i) * 0.1f), drag));
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.scene().node(box)->transform == someTransform(5.0f));
        // A second drag is its own step.
        int drag2 = nextInteractionId();
        doc.undoStack()->push(new SetTransformCommand(&doc, box, someTransform(7), drag2));
        doc.undoStack()->push(new SetTransformCommand(&doc, box, someTransform(8), drag2));
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QVERIFY(doc.scene().node(box)->transform == someTransform(5.0f));
        doc.undoStack()->undo();
        QVERIFY(doc.scene().node(box)->transform == original);
        // Slider drags on a material merge the same way.
        int slide = nextInteractionId();
        for (int i = 0; i < 10; ++i)
            doc.undoStack()->push(new SetMaterialFactorCommand(&doc, 4, MaterialFactor::Metallic, glm::vec4(0.1f * i), slide));
        QCOMPARE(doc.undoStack()->index(), 1);
    }

    void modifiedFlagFollowsUndo()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        QVERIFY(!doc.isModified());
        QSignalSpy spy(&doc, &Document::changed);
        doc.undoStack()->push(new RenameNodeCommand(&doc, findNode(doc.scene(), "Lamp"), "Bulb"));
        QVERIFY(doc.isModified());
        QVERIFY(spy.count() >= 1);
        doc.undoStack()->undo();
        QVERIFY(!doc.isModified());
    }

    void modifiedChangedFollowsUndoAndSave()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        QSignalSpy modified(&doc, &Document::modifiedChanged);
        const NodeId lamp = findNode(doc.scene(), "Lamp");
        doc.undoStack()->push(new RenameNodeCommand(&doc, lamp, "Bulb"));
        doc.undoStack()->push(new RenameNodeCommand(&doc, lamp, "Light"));
        QCOMPARE(modified.count(), 1); // once on the way out of clean, not per step
        QCOMPARE(modified.last().at(0).toBool(), true);
        doc.markSaved();
        QCOMPARE(modified.count(), 2);
        QCOMPARE(modified.last().at(0).toBool(), false);
        doc.undoStack()->undo(); // away from the saved state again
        QVERIFY(doc.isModified());
        QCOMPARE(modified.count(), 3);
        doc.reset(makeDefaultScene(), {});
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.count(), 4);
    }

    void markModifiedSurvivesUndoUntilSaveOrReset()
    {
        // A restored autosave: clean undo stack, but the scene is not what its file holds.
        Document doc;
        doc.reset(makeDefaultScene(), QStringLiteral("/tmp/scene.gltf"));
        QSignalSpy modified(&doc, &Document::modifiedChanged);
        doc.markModified();
        QVERIFY(doc.isModified());
        QVERIFY(doc.undoStack()->isClean());
        QCOMPARE(modified.count(), 1);
        doc.markModified(); // no news
        QCOMPARE(modified.count(), 1);
        // An edit and its undo bring the stack back to clean; the document stays modified.
        doc.undoStack()->push(new RenameNodeCommand(&doc, findNode(doc.scene(), "Lamp"), "Bulb"));
        doc.undoStack()->undo();
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(doc.isModified());
        QCOMPARE(modified.count(), 1);
        doc.markSaved();
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.count(), 2);
        QCOMPARE(modified.last().at(0).toBool(), false);

        doc.markModified();
        doc.reset(makeDefaultScene(), {});
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.last().at(0).toBool(), false);
    }

    void randomSessionMatchesReplay()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        const Scene initial = doc.scene();
        std::mt19937 rng(12345);
        std::vector<Op> effective; // the ops on the stack below its index
        auto pickNode = [&](const Scene& s) {
            std::vector<NodeId> ids;
            for (const auto& [id, n] : s.nodes)
                ids.push_back(id);
            return ids.empty() ? kNoNode : ids[rng() % ids.size()];
        };
        auto apply = [](Document& d, const Op& op) -> QUndoCommand* {
            switch (op.kind) {
            case Op::Rename: return new RenameNodeCommand(&d, op.node, op.name);
            case Op::Move: return new SetTransformCommand(&d, op.node, someTransform(op.value));
            case Op::Reparent: return new ReparentNodeCommand(&d, op.node, op.other, op.index);
            case Op::Delete: return new DeleteNodeCommand(&d, op.node);
            case Op::Duplicate: return new DuplicateNodeCommand(&d, op.node);
            case Op::Material: return new SetMaterialFactorCommand(&d, op.index, MaterialFactor::Roughness, glm::vec4(op.value));
            }
            return nullptr;
        };
        int steps = 0;
        for (int i = 0; i < 3000; ++i) {
            int r = int(rng() % 10);
            QUndoStack* stack = doc.undoStack();
            if (r < 2 && stack->canUndo()) {
                stack->undo();
                continue;
            }
            if (r == 2 && stack->canRedo()) {
                stack->redo();
                continue;
            }
            NodeId n = pickNode(doc.scene());
            if (n == kNoNode)
                break;
            Op op{Op::Kind(rng() % 6)};
            op.node = n;
            op.value = float(rng() % 1000) * 0.01f;
            op.name = "n" + std::to_string(i);
            op.index = int(rng() % 3);
            if (op.kind == Op::Reparent)
                op.other = (rng() % 4 == 0) ? kNoNode : pickNode(doc.scene());
            if (op.kind == Op::Material)
                op.index = int(rng() % doc.scene().materials.size());
            if (op.kind == Op::Delete && doc.scene().nodes.size() < 6)
                op.kind = Op::Duplicate;
            if (op.kind == Op::Duplicate && doc.scene().nodes.size() > 80)
                op.kind = Op::Delete;
            QUndoCommand* cmd = apply(doc, op);
            if (cmd->isObsolete()) {
                delete cmd;
                continue;
            }
            // The ops that stay effective are those below the stack's index.
            effective.resize(std::size_t(stack->index()));
            stack->push(cmd);
            effective.push_back(op);
            ++steps;
        }
        QVERIFY(steps > 1000);
        effective.resize(std::size_t(doc.undoStack()->index()));
        const Scene final = doc.scene();

        // Replay the effective ops on a fresh document. Duplicates made new ids in both runs;
        // map the session's ids to the replay's through the nodes each duplicate created.
        Document replay;
        replay.reset(makeDefaultScene(), {});
        std::map<NodeId, NodeId> idMap;
        auto mapId = [&](NodeId id) { auto it = idMap.find(id); return it == idMap.end() ? id : it->second; };
        for (std::size_t k = 0; k < effective.size(); ++k) {
            Op op = effective[k];
            op.node = mapId(op.node);
            op.other = mapId(op.other);
            QUndoCommand* cmd = apply(replay, op);
            QVERIFY(!cmd->isObsolete());
            replay.undoStack()->push(cmd);
            auto* session = dynamic_cast<const DuplicateNodeCommand*>(doc.undoStack()->command(int(k)));
            auto* replayed = dynamic_cast<const DuplicateNodeCommand*>(cmd);
            QCOMPARE(bool(session), bool(replayed));
            if (session) {
                QCOMPARE(session->copy().nodes.size(), replayed->copy().nodes.size());
                for (std::size_t j = 0; j < session->copy().nodes.size(); ++j)
                    idMap[session->copy().nodes[j].id] = replayed->copy().nodes[j].id;
            }
        }
        QVERIFY2(replay.scene().equivalent(final), "replaying the effective commands gives another scene");

        // Undo everything: back to the start exactly; redo everything: the end exactly.
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(doc.scene() == initial);
        while (doc.undoStack()->canRedo())
            doc.undoStack()->redo();
        QVERIFY(doc.scene() == final);
    }

    void recordedCameraPathPlaysBackAndSurvivesSaving()
    {
        // A recording (samples of a camera circling the room at 30 Hz for 4 s, looking at the
        // centre) kept as a camera, a node and a glTF animation by one undoable command; the
        // animation posed at each sample's time puts the camera where it was recorded.
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        const std::size_t cameras = doc.scene().cameras.size(), animations = doc.scene().animations.size();
        std::vector<CameraKey> samples;
        for (int i = 0; i <= 120; ++i) {
            const float t = float(i) / 30.0f, a = 0.4f * t;
            CameraKey k;
            k.time = t;
            k.position = glm::vec3(4.0f * std::sin(a), 1.6f, 4.0f * std::cos(a));
            const glm::mat4 view = glm::lookAt(k.position, glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0, 1, 0));
            k.rotation = glm::normalize(glm::quat_cast(glm::mat3(glm::inverse(view))));
            k.yfov = 0.9f;
            samples.push_back(k);
        }
        const CameraTrack track = CameraTrack::fromSamples(samples, 1e-3f);
        QVERIFY(track.keys().size() < samples.size() / 2);
        auto* command = new RecordCameraPathCommand(&doc, track, "Camera path 1", 0.05f, 100.0f);
        doc.undoStack()->push(command);
        const NodeId node = command->nodeId();
        QCOMPARE(doc.scene().cameras.size(), cameras + 1);
        QCOMPARE(doc.scene().animations.size(), animations + 1);
        QVERIFY(doc.scene().node(node) && doc.scene().node(node)->camera == int(cameras));

        auto checkPlayback = [&](const Scene& scene, double tolerance) {
            const Animation& clip = scene.animations.back();
            double worstPosition = 0.0, worstAngle = 0.0;
            for (const CameraKey& k : samples) {
                const Pose pose = AnimationEvaluator::evaluate(scene, clip, k.time);
                RenderCamera c;
                if (!RenderSceneBuilder::sceneCamera(scene, "Camera path 1", &c, &pose))
                    return false;
                const glm::mat4 world = glm::inverse(c.view);
                worstPosition = std::max(worstPosition, double(glm::distance(glm::vec3(world[3]), k.position)));
                const glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(world)));
                worstAngle = std::max(worstAngle, 2.0 * std::acos(std::min(1.0, double(std::abs(glm::dot(q, k.rotation))))));
                if (std::abs(c.yfov - 0.9f) > 1e-6f)
                    return false;
            }
            qInfo("played back against the recording: worst position %.5f, worst angle %.5f rad", worstPosition, worstAngle);
            return worstPosition < tolerance && worstAngle < 0.01;
        };
        QVERIFY(checkPlayback(doc.scene(), 0.01));

        doc.undoStack()->undo();
        QCOMPARE(doc.scene().cameras.size(), cameras);
        QCOMPARE(doc.scene().animations.size(), animations);
        QVERIFY(!doc.scene().node(node));
        doc.undoStack()->redo();
        QVERIFY(doc.scene().node(node)); // the same node again
        QCOMPARE(doc.scene().animations.size(), animations + 1);

        // Saved and opened again: a standard camera-node animation any glTF viewer plays.
        QTemporaryDir dir;
        const std::string path = dir.filePath("path.gltf").toStdString();
        QVERIFY(GltfExporter::save(doc.scene(), path).empty());
        const ImportResult again = GltfImporter::load(path);
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY(checkPlayback(again.scene, 0.01));
    }

    void cameraPathKeysEditWithUndoAndSurviveSaving()
    {
        // Keyed by hand: three keys that also zoom. Lucent plays the keys (field of view too);
        // the clip's channels are the same path sampled for other viewers.
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        CameraTrack track;
        auto key = [](float t, glm::vec3 p, float yaw, float yfov) {
            CameraKey k;
            k.time = t;
            k.position = p;
            k.rotation = glm::angleAxis(yaw, glm::vec3(0, 1, 0));
            k.yfov = yfov;
            return k;
        };
        track.insert(key(0.0f, {0, 1.5f, 5}, 0.0f, 0.6f));
        track.insert(key(2.0f, {3, 1.5f, 3}, 0.8f, 0.9f));
        track.insert(key(4.0f, {4, 2.0f, -1}, 1.5f, 0.7f));
        doc.undoStack()->push(new RecordCameraPathCommand(&doc, track, "Keyed", 0.05f, 100.0f));
        const int clip = int(doc.scene().animations.size()) - 1;
        QVERIFY(doc.scene().animations[clip].cameraKeys == track.keys());

        auto cameraAt = [](const Scene& scene, int index, float t) {
            const Pose pose = AnimationEvaluator::evaluate(scene, scene.animations[std::size_t(index)], t);
            RenderCamera c;
            if (!RenderSceneBuilder::sceneCamera(scene, "Keyed", &c, &pose))
                qFatal("no camera");
            return c;
        };
        auto positionOf = [](const RenderCamera& c) { return glm::vec3(glm::inverse(c.view)[3]); };
        // The field of view follows the keys: core glTF cannot animate it, the keys can.
        QCOMPARE(cameraAt(doc.scene(), clip, 1.0f).yfov, track.evaluate(1.0f).yfov);
        QCOMPARE(cameraAt(doc.scene(), clip, 1.0f).yfov, 0.75f);
        QVERIFY(glm::distance(positionOf(cameraAt(doc.scene(), clip, 3.0f)), track.evaluate(3.0f).position) < 1e-5f);

        const Animation original = doc.scene().animations[clip];
        QSignalSpy edited(&doc, &Document::animationEdited);
        // Add a key at 1 s, move the 2 s key to 3 s (a drag of three steps: one undo step), delete
        // the first key.
        CameraTrack t1(original.cameraKeys);
        t1.insert(key(1.0f, {1, 3.0f, 4}, 0.2f, 0.5f));
        doc.undoStack()->push(new EditCameraTrackCommand(&doc, clip, t1, "Add camera key"));
        QCOMPARE(doc.scene().animations[clip].cameraKeys.size(), std::size_t(4));
        QVERIFY(glm::distance(positionOf(cameraAt(doc.scene(), clip, 1.0f)), glm::vec3(1, 3.0f, 4)) < 1e-5f);
        QCOMPARE(cameraAt(doc.scene(), clip, 1.0f).yfov, 0.5f);
        // The samples other viewers play pass through the new key too.
        {
            const Animation& a = doc.scene().animations[clip];
            const auto v = AnimationEvaluator::sample(a.samplers[a.channels[0].sampler], 1.0f, AnimationPath::Translation);
            QVERIFY(glm::distance(glm::vec3(v[0], v[1], v[2]), glm::vec3(1, 3.0f, 4)) < 1e-5f);
        }
        const int drag = nextInteractionId();
        int index = 2;
        CameraTrack t2 = t1;
        for (float to : {2.4f, 2.7f, 3.0f}) {
            index = t2.retime(index, to);
            doc.undoStack()->push(new EditCameraTrackCommand(&doc, clip, t2, "Move camera key", drag));
        }
        QCOMPARE(doc.undoStack()->count(), 3); // record, add, one merged move
        QCOMPARE(doc.scene().animations[clip].cameraKeys[2].time, 3.0f);
        CameraTrack t3 = t2;
        t3.remove(0);
        doc.undoStack()->push(new EditCameraTrackCommand(&doc, clip, t3, "Delete camera key"));
        QCOMPARE(doc.scene().animations[clip].cameraKeys.size(), std::size_t(3));
        QCOMPARE(doc.scene().animations[clip].duration(), 4.0f);
        QVERIFY(edited.count() >= 5);
        // A path keeps at least one key, and an edit that changes nothing adds no step.
        const int steps = doc.undoStack()->count();
        doc.undoStack()->push(new EditCameraTrackCommand(&doc, clip, CameraTrack(), "Delete camera key"));
        doc.undoStack()->push(new EditCameraTrackCommand(&doc, clip, t3, "Nothing"));
        QCOMPARE(doc.undoStack()->count(), steps);

        // Saved with other extras beside the keys, and opened again: the same keys, bit for bit.
        Animation withExtras = doc.scene().animations[clip];
        withExtras.extras = R"({"author":"test"})";
        doc.replaceAnimation(clip, withExtras);
        QTemporaryDir dir;
        const std::string path = dir.filePath("keyed.gltf").toStdString();
        QVERIFY(GltfExporter::save(doc.scene(), path).empty());
        const Scene saved = doc.scene();
        ImportResult again = GltfImporter::load(path);
        QVERIFY2(again.ok, again.error.c_str());
        const Animation& back = again.scene.animations[clip];
        QVERIFY(back.cameraKeys == doc.scene().animations[clip].cameraKeys);
        QCOMPARE(back.extras, std::string(R"({"author":"test"})"));
        QCOMPARE(cameraAt(again.scene, clip, 3.5f).yfov, cameraAt(doc.scene(), clip, 3.5f).yfov);

        // Undo back to the recording: exactly the clip as recorded.
        for (int i = 0; i < 3; ++i)
            doc.undoStack()->undo();
        QVERIFY(doc.scene().animations[clip] == original);

        // Keys that do not make a path are dropped with a warning; the clip plays its samples.
        {
            std::ifstream in(path);
            nlohmann::json j = nlohmann::json::parse(in);
            j["animations"][clip]["extras"]["lucentCameraTrack"]["keys"][0][8] = -1.0; // a negative field of view
            std::ofstream(path, std::ios::trunc) << j.dump();
        }
        again = GltfImporter::load(path);
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY(again.scene.animations[clip].cameraKeys.empty());
        bool warned = false;
        for (const std::string& w : again.warnings)
            warned |= w.find("camera path keys are not valid") != std::string::npos;
        QVERIFY(warned);
        QVERIFY(glm::distance(positionOf(cameraAt(again.scene, clip, 3.0f)), positionOf(cameraAt(saved, clip, 3.0f)))
                < 0.02f);
    }

    void cameraPathJoinsAClipAndPlaysOnItsClock()
    {
        // A clip that spins the blue box; a camera path keyed while it is shown joins it, so
        // box and camera move on one clock, here and in any viewer, and undo restores the clip.
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        const NodeId box = findNode(doc.scene(), "Blue box");
        QVERIFY(box != kNoNode);
        Animation spin;
        spin.name = "Spin";
        AnimationSampler s;
        s.components = 4;
        s.times = {0.0f, 3.0f};
        const glm::quat q1 = glm::angleAxis(1.5f, glm::vec3(0, 1, 0));
        s.values = {0, 0, 0, 1, q1.x, q1.y, q1.z, q1.w};
        spin.samplers.push_back(s);
        spin.channels.push_back({0, box, AnimationPath::Rotation});
        doc.appendAnimation(spin);
        const int clip = int(doc.scene().animations.size()) - 1;
        const Animation before = doc.scene().animations[clip];

        CameraTrack track;
        CameraKey a, b;
        a.position = {0, 1, 6};
        b.time = 2.0f;
        b.position = {4, 2, 4};
        b.yfov = 0.5f;
        track.insert(a);
        track.insert(b);
        auto* command = new RecordCameraPathCommand(&doc, track, "Fly-by", 0.05f, 100.0f, clip);
        doc.undoStack()->push(command);
        QCOMPARE(command->animationIndex(), clip);
        QCOMPARE(int(doc.scene().animations.size()), clip + 1); // no clip of its own
        const Animation& joined = doc.scene().animations[clip];
        QCOMPARE(joined.cameraNode(), command->nodeId());
        QCOMPARE(joined.duration(), 3.0f); // the longer of the two

        auto check = [&](const Scene& scene, NodeId boxId) {
            const Pose pose = AnimationEvaluator::evaluate(scene, scene.animations[std::size_t(clip)], 2.0f);
            RenderCamera c;
            if (!RenderSceneBuilder::sceneCamera(scene, "Fly-by", &c, &pose))
                return false;
            const bool camera = glm::distance(glm::vec3(glm::inverse(c.view)[3]), b.position) < 1e-4f && c.yfov == 0.5f;
            const auto spun = pose.transforms.find(boxId);
            const bool boxMoves = spun != pose.transforms.end()
                                  && std::abs(glm::angle(spun->second.rotation) - 1.0f) < 1e-3f; // 2/3 of 1.5 rad
            return camera && boxMoves;
        };
        QVERIFY(check(doc.scene(), box));

        // Saved and opened again: the keys still drive the camera node, not the box.
        QTemporaryDir dir;
        const std::string path = dir.filePath("joined.glb").toStdString();
        QVERIFY(GltfExporter::save(doc.scene(), path).empty());
        const ImportResult again = GltfImporter::load(path);
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY(again.scene.animations[clip].cameraKeys == joined.cameraKeys);
        QCOMPARE(again.scene.node(again.scene.animations[clip].cameraNode())->name, std::string("Fly-by"));
        QVERIFY(check(again.scene, findNode(again.scene, "Blue box")));

        doc.undoStack()->undo();
        QVERIFY(doc.scene().animations[clip] == before);
        QVERIFY(!doc.scene().node(command->nodeId()));
        // A clip already holding a camera path gets the next one as a clip of its own.
        doc.undoStack()->redo();
        auto* second = new RecordCameraPathCommand(&doc, track, "Second", 0.05f, 100.0f, clip);
        doc.undoStack()->push(second);
        QCOMPARE(second->animationIndex(), clip + 1);
    }
};

QTEST_GUILESS_MAIN(CommandsTest)
#include "CommandsTest.moc"
