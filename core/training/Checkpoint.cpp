#include "training/Checkpoint.h"
#include "io/AtomicFile.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QJsonDocument>

#include <algorithm>
#include <sstream>

namespace ib {

namespace {
struct CheckpointText {
    Q_DECLARE_TR_FUNCTIONS(Checkpoint)
};
const char *kMagic = "inbetween-studio checkpoint";
} // namespace

std::filesystem::path previousCheckpointPath(const std::filesystem::path &path)
{
    std::filesystem::path p = path;
    p += ".prev";
    return p;
}

Status saveCheckpoint(const std::filesystem::path &path, InbetweenNet &net, torch::optim::Optimizer *optimizer,
                      const CheckpointInfo &info)
{
    std::ostringstream bytes;
    try {
        torch::serialize::OutputArchive archive;
        archive.write("magic", c10::IValue(std::string(kMagic)));
        archive.write("formatVersion", c10::IValue(int64_t(info.formatVersion)));
        archive.write("settings", c10::IValue(QJsonDocument(info.settings.toJson()).toJson(QJsonDocument::Compact).toStdString()));
        archive.write("iteration", c10::IValue(info.iteration));
        archive.write("trainedSeconds", c10::IValue(info.trainedSeconds));
        archive.write("rngState", c10::IValue(info.rngState));
        archive.write("imageWidth", c10::IValue(int64_t(info.imageWidth)));
        archive.write("imageHeight", c10::IValue(int64_t(info.imageHeight)));
        archive.write("lossHistory", torch::tensor(info.lossHistory.empty() ? std::vector<float>{} : info.lossHistory));
        archive.write("refinementAccepted", c10::IValue(info.refinementAccepted));
        archive.write("refinementScore", c10::IValue(info.refinementScore));
        archive.write("baseScore", c10::IValue(info.baseScore));
        archive.write("refinementTriplets", c10::IValue(int64_t(info.refinementTriplets)));
        torch::serialize::OutputArchive model;
        // Weights are stored on the CPU so a GPU-trained model opens anywhere.
        for (const auto &p : net->named_parameters())
            model.write(p.key(), p.value().detach().to(torch::kCPU));
        archive.write("model", model);
        if (optimizer) {
            torch::serialize::OutputArchive opt;
            optimizer->save(opt);
            archive.write("optimizer", opt);
        }
        archive.save_to(bytes);
    } catch (const c10::Error &e) {
        return Status::failure(toStd(CheckpointText::tr("Cannot serialise the checkpoint %1: %2")
                                         .arg(displayPath(path), QString::fromStdString(e.what_without_backtrace()))));
    }

    // Keep the last complete checkpoint beside the new one until it is in place.
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
        const auto prev = previousCheckpointPath(path);
        const auto prevTmp = temporarySiblingFor(prev);
        std::filesystem::remove(prevTmp, ec);
        std::filesystem::create_hard_link(path, prevTmp, ec);
        if (!ec)
            std::filesystem::rename(prevTmp, prev, ec);
    }
    return writeFileAtomic(path, bytes.str());
}

Result<Checkpoint> Checkpoint::read(const std::filesystem::path &path)
{
    const QString name = displayPath(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return Status::badInput(toStd(CheckpointText::tr("The model file %1 does not exist").arg(name)));
    Checkpoint c;
    c.m_path = path;
    c.m_archive = std::make_shared<torch::serialize::InputArchive>();
    try {
        c.m_archive->load_from(path.string());
    } catch (const std::exception &) {
        return Status::badInput(toStd(CheckpointText::tr("%1 is not a complete model file (truncated or damaged)").arg(name)));
    }
    try {
        c10::IValue v;
        if (!c.m_archive->try_read("magic", v) || !v.isString() || v.toStringRef() != kMagic)
            return Status::badInput(toStd(CheckpointText::tr("%1 is not an inbetween-studio model file").arg(name)));
        c.m_archive->read("formatVersion", v);
        c.m_info.formatVersion = int(v.toInt());
        if (c.m_info.formatVersion != kCheckpointFormatVersion)
            return Status::badInput(toStd(CheckpointText::tr("%1 has model format version %2; this program reads version %3")
                                              .arg(name).arg(c.m_info.formatVersion).arg(kCheckpointFormatVersion)));
        c.m_archive->read("settings", v);
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(v.toStringRef()), &parseError);
        std::string error;
        auto settings = TrainingSettings::fromJson(doc.object(), &error);
        if (!settings)
            return Status::badInput(toStd(CheckpointText::tr("%1 has unreadable training settings: %2").arg(name, QString::fromStdString(error))));
        c.m_info.settings = *settings;
        c.m_archive->read("iteration", v);
        c.m_info.iteration = v.toInt();
        c.m_archive->read("trainedSeconds", v);
        c.m_info.trainedSeconds = v.toDouble();
        c.m_archive->read("rngState", v);
        c.m_info.rngState = v.toStringRef();
        c.m_archive->read("imageWidth", v);
        c.m_info.imageWidth = int(v.toInt());
        c.m_archive->read("imageHeight", v);
        c.m_info.imageHeight = int(v.toInt());
        torch::Tensor history;
        c.m_archive->read("lossHistory", history);
        history = history.to(torch::kFloat32).contiguous();
        c.m_info.lossHistory.assign(history.data_ptr<float>(), history.data_ptr<float>() + history.numel());
        // Written since the refinement check exists; older files keep the network.
        if (c.m_archive->try_read("refinementAccepted", v) && v.isBool())
            c.m_info.refinementAccepted = v.toBool();
        if (c.m_archive->try_read("refinementScore", v) && v.isDouble())
            c.m_info.refinementScore = v.toDouble();
        if (c.m_archive->try_read("baseScore", v) && v.isDouble())
            c.m_info.baseScore = v.toDouble();
        if (c.m_archive->try_read("refinementTriplets", v) && v.isInt())
            c.m_info.refinementTriplets = int(std::clamp<int64_t>(v.toInt(), 0, 1 << 20));
    } catch (const std::exception &) {
        return Status::badInput(toStd(CheckpointText::tr("%1 is missing parts of a model file").arg(name)));
    }
    return c;
}

Result<InbetweenNet> Checkpoint::restoreModel(torch::Device device) const
{
    InbetweenNet net(m_info.settings.network);
    try {
        torch::serialize::InputArchive model;
        m_archive->read("model", model);
        torch::NoGradGuard noGrad;
        for (auto &p : net->named_parameters()) {
            torch::Tensor stored;
            model.read(p.key(), stored);
            if (stored.sizes() != p.value().sizes())
                throw std::runtime_error("shape");
            p.value().copy_(stored);
        }
    } catch (const std::exception &) {
        return Status::badInput(toStd(CheckpointText::tr("%1: the stored weights do not match the network its settings describe")
                                          .arg(displayPath(m_path))));
    }
    net->to(device);
    return net;
}

Status Checkpoint::restoreOptimizer(torch::optim::Optimizer &optimizer) const
{
    try {
        torch::serialize::InputArchive opt;
        if (!m_archive->try_read("optimizer", opt))
            return Status::badInput(toStd(CheckpointText::tr("%1 holds no optimizer state; it cannot be resumed").arg(displayPath(m_path))));
        optimizer.load(opt);
    } catch (const std::exception &) {
        return Status::badInput(toStd(CheckpointText::tr("%1: the optimizer state is damaged").arg(displayPath(m_path))));
    }
    return Status::success();
}

namespace {
// QString, not std::string, in the signature: lupdate takes a function
// whose return type names std:: for a member of std and loses the
// translation context.
QString correctionUseText(const CheckpointInfo &info)
{
    if (!(info.settings.alignInputs && info.settings.network.residual))
        return QString();
    if (info.settings.erasesFromHeldDrawings())
        return CheckpointText::tr("The network's correction is not used: the motion holds this cut's drawings, and erasing "
                                  "from a held drawing would only break its lines.");
    if (info.refinementTriplets == 0)
        return CheckpointText::tr("The network's correction is not used: the cut is too short to check it on drawings "
                                  "held out of training. Inbetweens come from the drawings moved along the motion.");
    const QString scores = CheckpointText::tr("%1 against %2 for the drawings moved along the motion, on %n inbetween(s) "
                                              "of the cut that it did not learn from",
                                              nullptr, info.refinementTriplets)
                               .arg(info.refinementScore, 0, 'g', 4)
                               .arg(info.baseScore, 0, 'g', 4);
    return info.refinementAccepted
               ? CheckpointText::tr("The network's correction is used: it scored %1 (lower is better).").arg(scores)
               : CheckpointText::tr("The network's correction is not used: it scored %1 (lower is better). "
                                    "Inbetweens come from the drawings moved along the motion.").arg(scores);
}
} // namespace

std::string describeCorrectionUse(const CheckpointInfo &info) { return toStd(correctionUseText(info)); }

} // namespace ib
