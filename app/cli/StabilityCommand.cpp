#include "StabilityCommand.h"

#include "GlCapabilities.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "io/AtomicFile.h"
#include "stability/MethodRenderer.h"
#include "stability/StabilityReport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace lucent {

namespace {

using Clock = std::chrono::steady_clock;

int usageError(const std::string& message)
{
    std::fprintf(stderr,
                 "lucent bench stability: %s\n"
                 "usage: lucent bench stability [--case ID...] [--markdown FILE] [--json FILE] [--images DIR] [--list]\n",
                 message.c_str());
    return 2;
}

QJsonObject toJson(const StabilityCaseResult& r)
{
    QJsonArray measures;
    for (const StabilityMeasure& m : r.measures)
        measures.append(QJsonObject{{"method", QString::fromStdString(m.method)},
                                    {"quantity", QString::fromStdString(m.quantity)},
                                    {"value", m.value},
                                    {"bounded", m.bounded},
                                    {"lo", std::isfinite(m.lo) ? QJsonValue(m.lo) : QJsonValue()},
                                    {"hi", std::isfinite(m.hi) ? QJsonValue(m.hi) : QJsonValue()},
                                    {"holds", m.holds()},
                                    {"why", QString::fromStdString(m.why)}});
    return {{"id", QString::fromStdString(r.id)}, {"title", QString::fromStdString(r.title)},
            {"finding", QString::fromStdString(r.finding)}, {"seconds", r.seconds}, {"measures", measures}};
}

} // namespace

int runStabilityCommand(const std::vector<std::string>& args)
{
    std::vector<std::string> only;
    std::string markdown, json, images;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--list") {
            for (const StabilityCase& c : stabilityCases())
                std::printf("%s\n", c.id.c_str());
            return 0;
        }
        if (a == "--case" || a == "--markdown" || a == "--json" || a == "--images") {
            if (i + 1 >= args.size() || args[i + 1].empty())
                return usageError(a + " needs a value");
            const std::string& v = args[++i];
            if (a == "--case")
                only.push_back(v);
            else if (a == "--images")
                images = v;
            else
                (a == "--markdown" ? markdown : json) = v;
        } else {
            return usageError("unknown argument " + a);
        }
    }
    std::vector<const StabilityCase*> cases;
    for (const StabilityCase& c : stabilityCases())
        if (only.empty() || std::find(only.begin(), only.end(), c.id) != only.end())
            cases.push_back(&c);
    for (const std::string& id : only) {
        bool known = false;
        for (const StabilityCase& c : stabilityCases())
            known = known || c.id == id;
        if (!known)
            return usageError("no case " + id + " (--list names them)");
    }

    std::vector<StabilityCaseResult> results;
    StabilityRunInfo info;
    std::string command = "lucent bench stability";
    for (std::size_t i = 1; i < args.size(); ++i)
        command += " " + args[i];
    info.command = command;
    const auto start = Clock::now();
    try {
        EglContext context;
        info.renderer = GlCapabilities::probe().renderer;
        MethodRenderer renderer(findShaderRoot());
        info.denoiser = renderer.denoiserDescription();
        for (const StabilityCase* c : cases) {
            if (!images.empty())
                renderer.setImageDirectory(images, c->id);
            StabilityCaseResult r = runStabilityCase(*c, renderer);
            std::printf("%s\n", stabilityTable(r).c_str());
            std::fflush(stdout);
            results.push_back(std::move(r));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench stability: error: %s\n", e.what());
        return 1;
    }
    info.seconds = std::chrono::duration<double>(Clock::now() - start).count();

    int failing = 0;
    for (const StabilityCaseResult& r : results)
        for (const StabilityMeasure& m : r.measures)
            failing += !m.holds();
    if (!markdown.empty()) {
        const std::string error = writeFileAtomically(markdown, stabilityMarkdown(results, info));
        if (!error.empty()) {
            std::fprintf(stderr, "lucent bench stability: error: %s\n", error.c_str());
            return 1;
        }
        std::printf("report written to %s\n", markdown.c_str());
    }
    if (!json.empty()) {
        QJsonArray list;
        for (const StabilityCaseResult& r : results)
            list.append(toJson(r));
        const QJsonObject root{{"renderer", QString::fromStdString(info.renderer)},
                               {"denoiser", QString::fromStdString(info.denoiser)},
                               {"seconds", info.seconds},
                               {"cases", list}};
        const std::string error = writeFileAtomically(json, QJsonDocument(root).toJson().toStdString());
        if (!error.empty()) {
            std::fprintf(stderr, "lucent bench stability: error: %s\n", error.c_str());
            return 1;
        }
        std::printf("results written to %s\n", json.c_str());
    }
    std::printf("%zu cases in %.1f s; %d bounds fail\n", results.size(), info.seconds, failing);
    return failing ? 1 : 0;
}

} // namespace lucent
