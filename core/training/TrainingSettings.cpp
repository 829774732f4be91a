#include "training/TrainingSettings.h"

#include <QCoreApplication>

namespace ib {

namespace {
struct PresetText {
    Q_DECLARE_TR_FUNCTIONS(PresetText)
};
} // namespace

const char *precisionName(Precision p) { return p == Precision::Float32 ? "fp32" : "bf16"; }

std::vector<std::string> presetNames() { return {"aligned", "quick", "scan", "cell", "scan-rotate"}; }

std::string presetList()
{
    const std::vector<std::string> names = presetNames();
    std::string out;
    for (size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return out;
}

std::optional<TrainingSettings> presetSettings(const std::string &name)
{
    TrainingSettings s;
    s.preset = name;
    if (name == "quick") {
        // Minutes on a 2-core CPU: quarter width, small crops and batches.
        s.network.shape.width = 0.25;
        s.cropWidth = 256;
        s.cropHeight = 256;
        s.batchSize = 4;
        s.learningRate = 5e-4;
        s.translationRange = 40;
        s.checkpointIntervalSeconds = 60;
        return s;
    }
    if (name == "aligned") {
        // quick, but the network sees motion-aligned drawings and learns the
        // correction; small shifts stand in for the flow's own errors.
        s.network.shape.width = 0.25;
        s.cropWidth = 256;
        s.cropHeight = 256;
        s.batchSize = 4;
        s.learningRate = 5e-4;
        s.translationRange = 6;
        s.alignInputs = true;
        // The clean-up stage is off: measured on ../shared/data it turned the
        // drawings' anti-aliased line edges to paper and raised the chamfer
        // distance (docs/quality.md); splatted line art is on white already.
        s.cleanOutput = false;
        s.network.residual = true;
        s.network.output = OutputActivation::Identity;
        s.checkpointIntervalSeconds = 60;
        return s;
    }
    // The paper's three settings (SPEC.md §6): crop 1024×512, δ = 40.
    s.network.shape.width = 1.0;
    s.cropWidth = 1024;
    s.cropHeight = 512;
    s.translationRange = 40;
    if (name == "scan") {
        s.mode = DrawingMode::Scan;
        s.batchSize = 13;
        s.learningRate = 2e-4;
        return s;
    }
    if (name == "cell") {
        s.mode = DrawingMode::Cel;
        s.batchSize = 13;
        s.learningRate = 2e-4;
        return s;
    }
    if (name == "scan-rotate") {
        s.mode = DrawingMode::Scan;
        s.batchSize = 8;
        s.learningRate = 2e-4;
        s.rotationDegrees = 20.0;
        s.rotationProbability = 0.5; // "translation or rotation"
        s.network.shape.lowStreamWidth = 2.0;
        return s;
    }
    return std::nullopt;
}

std::string presetDescription(const std::string &name)
{
    if (name == "quick")
        return PresetText::tr("the paper's method with a quarter-width network, 256×256 crops, batch 4: minutes on a CPU").toStdString();
    if (name == "aligned")
        return PresetText::tr("recommended: drawings moved to the middle along optical flow picked for this cut; the quick network learns a correction, kept only where it helps").toStdString();
    if (name == "scan")
        return PresetText::tr("the paper's douga setting: full network, 1024×512 crops, batch 13, lr 2e-4").toStdString();
    if (name == "cell")
        return PresetText::tr("the paper's cel setting: full network, cel loss weights, batch 13").toStdString();
    if (name == "scan-rotate")
        return PresetText::tr("the paper's douga 2 setting: rotation ±20°, doubled low-res channels, batch 8").toStdString();
    return {};
}

QJsonObject TrainingSettings::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("preset")] = QString::fromStdString(preset);
    o[QStringLiteral("width")] = network.shape.width;
    o[QStringLiteral("lowStreamWidth")] = network.shape.lowStreamWidth;
    o[QStringLiteral("outputActivation")] = QString::fromLatin1(activationName(network.output));
    o[QStringLiteral("mode")] = QString::fromLatin1(modeName(mode));
    o[QStringLiteral("cropWidth")] = cropWidth;
    o[QStringLiteral("cropHeight")] = cropHeight;
    o[QStringLiteral("batchSize")] = batchSize;
    o[QStringLiteral("learningRate")] = learningRate;
    o[QStringLiteral("translationRange")] = translationRange;
    o[QStringLiteral("rotationDegrees")] = rotationDegrees;
    o[QStringLiteral("rotationProbability")] = rotationProbability;
    o[QStringLiteral("precision")] = QString::fromLatin1(precisionName(precision));
    o[QStringLiteral("seed")] = QString::number(seed);
    o[QStringLiteral("checkpointIntervalSeconds")] = checkpointIntervalSeconds;
    o[QStringLiteral("alignInputs")] = alignInputs;
    o[QStringLiteral("residual")] = network.residual;
    o[QStringLiteral("residualFromFirst")] = network.residualFromFirst;
    o[QStringLiteral("eraseOnly")] = network.eraseOnly;
    o[QStringLiteral("cleanOutput")] = cleanOutput;
    o[QStringLiteral("motionFlow")] = QString::fromLatin1(motionFlowName(motion.flow));
    o[QStringLiteral("motionBlur")] = motion.blur;
    o[QStringLiteral("motionWarpShare")] = motion.warpShare;
    o[QStringLiteral("motionArcs")] = motion.arcs;
    return o;
}

std::optional<TrainingSettings> TrainingSettings::fromJson(const QJsonObject &o, std::string *error)
{
    auto fail = [&](const char *field) {
        if (error)
            *error = std::string("bad or missing field '") + field + "'";
        return std::nullopt;
    };
    TrainingSettings s;
    auto number = [&](const char *key, double lo, double hi, double *out) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isDouble() || v.toDouble() < lo || v.toDouble() > hi)
            return false;
        *out = v.toDouble();
        return true;
    };
    double d = 0;
    s.preset = o.value(QStringLiteral("preset")).toString().toStdString();
    if (!number("width", 0.01, 16, &s.network.shape.width)) return fail("width");
    if (!number("lowStreamWidth", 0.01, 16, &s.network.shape.lowStreamWidth)) return fail("lowStreamWidth");
    if (!parseActivation(o.value(QStringLiteral("outputActivation")).toString().toStdString(), &s.network.output)) return fail("outputActivation");
    const QString mode = o.value(QStringLiteral("mode")).toString();
    if (mode == QLatin1String("scan")) s.mode = DrawingMode::Scan;
    else if (mode == QLatin1String("cel")) s.mode = DrawingMode::Cel;
    else return fail("mode");
    if (!number("cropWidth", 16, 16384, &d)) return fail("cropWidth");
    s.cropWidth = int(d);
    if (!number("cropHeight", 16, 16384, &d)) return fail("cropHeight");
    s.cropHeight = int(d);
    if (!number("batchSize", 1, 4096, &d)) return fail("batchSize");
    s.batchSize = int(d);
    if (!number("learningRate", 0, 1, &s.learningRate)) return fail("learningRate");
    if (!number("translationRange", 0, 4096, &d)) return fail("translationRange");
    s.translationRange = int(d);
    if (!number("rotationDegrees", 0, 180, &s.rotationDegrees)) return fail("rotationDegrees");
    if (!number("rotationProbability", 0, 1, &s.rotationProbability)) return fail("rotationProbability");
    const QString precision = o.value(QStringLiteral("precision")).toString();
    if (precision == QLatin1String("fp32")) s.precision = Precision::Float32;
    else if (precision == QLatin1String("bf16")) s.precision = Precision::BFloat16;
    else return fail("precision");
    bool ok = false;
    s.seed = o.value(QStringLiteral("seed")).toString().toULongLong(&ok);
    if (!ok) return fail("seed");
    if (!number("checkpointIntervalSeconds", kMinCheckpointIntervalSeconds, 1e7, &s.checkpointIntervalSeconds)) return fail("checkpointIntervalSeconds");
    for (auto [key, field] : {std::pair{"alignInputs", &s.alignInputs}, std::pair{"cleanOutput", &s.cleanOutput},
                               std::pair{"residual", &s.network.residual},
                               std::pair{"residualFromFirst", &s.network.residualFromFirst},
                               std::pair{"eraseOnly", &s.network.eraseOnly}}) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            continue; // written before the option existed: the paper's behaviour
        if (!v.isBool())
            return fail(key);
        *field = v.toBool();
    }
    // Both written since per-cut calibration; older files use the defaults.
    if (o.contains(QStringLiteral("motionFlow"))
        && !parseMotionFlow(o.value(QStringLiteral("motionFlow")).toString().toStdString(), &s.motion.flow))
        return fail("motionFlow");
    if (o.contains(QStringLiteral("motionBlur")) && !number("motionBlur", 0, 1, &s.motion.blur))
        return fail("motionBlur");
    // Written since the cel blend with the cross-fade; older files moved cels whole.
    if (o.contains(QStringLiteral("motionWarpShare")) && !number("motionWarpShare", 0, 1, &s.motion.warpShare))
        return fail("motionWarpShare");
    // Written since arcs through the drawings around; older files moved straight.
    if (o.contains(QStringLiteral("motionArcs"))) {
        const QJsonValue arcs = o.value(QStringLiteral("motionArcs"));
        if (!arcs.isBool())
            return fail("motionArcs");
        s.motion.arcs = arcs.toBool();
    }
    return s;
}

} // namespace ib
