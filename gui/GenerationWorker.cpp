#include "GenerationWorker.h"

#include "ImageConvert.h"

#include "generation/Generation.h"
#include "io/Cut.h"
#include "io/ImageIo.h"
#include "generation/MotionInterpolator.h"
#include "generation/PixelGrid.h"
#include "generation/NetworkInterpolator.h"
#include "generation/SheetGeneration.h"
#include "net/CpuMemory.h"
#include "net/Device.h"
#include "training/Checkpoint.h"
#include "util/CancelToken.h"

#include <QPointer>

namespace ib {

GenerationWorker::GenerationWorker(QObject *parent) : QObject(parent) { qRegisterMetaType<ib::GenerationOutcome>(); }

GenerationWorker::~GenerationWorker()
{
    cancel();
    wait();
}

void GenerationWorker::cancel()
{
    if (m_cancel)
        m_cancel->cancel();
}

void GenerationWorker::wait()
{
    if (m_thread.joinable())
        m_thread.join();
}

bool GenerationWorker::start(const GenerationJob &job)
{
    if (m_active)
        return false;
    wait();
    m_cancel = std::make_shared<CancelToken>();
    m_active = true;
    auto cancel = m_cancel;
    m_thread = std::thread([this, job, cancel] {
        GenerationOutcome outcome;
        outcome.factor = job.factor;
        outcome.outputFolder = job.outputFolder;
        int done = 0;
        try {
            const CpuMemoryJobScope memoryScope; // declared before the network it outlives
            auto device = resolveDevice(job.device.toStdString());
            if (!device.ok())
                throw std::runtime_error(device.status().message);
            std::unique_ptr<Interpolator> model;
            int pixelBlock = 1;
            if (job.checkpointPath.isEmpty()) {
                // No model: the drawings moved along the motion picked for this cut.
                auto motion = std::make_unique<MotionInterpolator>(MotionInterpolator::forCut(job.cut->drawings, detectMode(*job.cut)));
                outcome.method = tr("from motion alone, no model (%1)").arg(QString::fromStdString(describeMotion(motion->motion(), motion->mode())));
                const DrawingMode mode = motion->mode();
                model = onPixelGrid(std::move(motion), job.cut->drawings, mode, &pixelBlock);
            } else {
                auto checkpoint = Checkpoint::read(job.checkpointPath.toStdString());
                if (!checkpoint.ok())
                    throw std::runtime_error(checkpoint.status().message);
                auto net = checkpoint->restoreModel(*device);
                if (!net.ok())
                    throw std::runtime_error(net.status().message);
                TilingSettings tiling;
                tiling.tileSize = std::max(64, job.tileSize / 16 * 16);
                const InferenceOptions inference = InferenceOptions::from(checkpoint->info().settings, checkpoint->info().refinementAccepted);
                model = onPixelGrid(std::make_unique<NetworkInterpolator>(*net, *device, checkpoint->info().settings.precision, tiling, inference),
                                    job.cut->drawings, inference, &pixelBlock);
            }
            if (pixelBlock > 1) {
                outcome.method = outcome.method.isEmpty()
                                     ? tr("with the cut's model, kept on the drawings' %1×%1 pixel grid").arg(pixelBlock)
                                     : tr("%1, kept on the drawings' %2×%2 pixel grid").arg(outcome.method).arg(pixelBlock);
            }
            Interpolator &interpolator = *model;
            GenerationRequest request;
            request.factor = job.factor;
            request.outputFolder = job.outputFolder.toStdString();
            GenerationCallbacks callbacks;
            callbacks.onProgress = [this, &done](const GenerationProgress &p) {
                done = p.framesDone;
                Q_EMIT progress(p.framesDone, p.framesTotal);
            };
            callbacks.onFrame = [this](int index, const cv::Mat &image) { Q_EMIT frameReady(index, toQImage(image)); };
            Status s = job.wholeSequence ? generateSequence(*job.cut, interpolator, request, cancel.get(), callbacks) : Status::success();
            int extrasTotal = 0;
            std::vector<SheetInbetween> needs;
            for (const GenerationExtra &extra : job.extras) {
                extrasTotal += int(extra.need.quarters.size());
                needs.push_back(extra.need);
            }
            if (!job.wholeSequence)
                Q_EMIT progress(0, extrasTotal);
            if (s.ok())
                s = makeSheetInbetweens(*job.cut, interpolator, needs, cancel.get(), [&](size_t item, size_t k, const cv::Mat &image) {
                    const GenerationExtra &extra = job.extras[item];
                    const std::filesystem::path file = extra.files[k].toStdString();
                    std::error_code ec;
                    std::filesystem::create_directories(file.parent_path(), ec);
                    Status saved = saveDrawing(file, image);
                    if (saved.ok()) {
                        ++outcome.inbetweensDone;
                        Q_EMIT extraReady(extra.keys[k], toQImage(image));
                        if (!job.wholeSequence)
                            Q_EMIT progress(outcome.inbetweensDone, extrasTotal);
                    }
                    return saved;
                });
            outcome.kind = s.ok() ? GenerationOutcome::Kind::Finished
                           : s.code == StatusCode::Cancelled ? GenerationOutcome::Kind::Cancelled
                                                             : GenerationOutcome::Kind::Failed;
            outcome.message = QString::fromStdString(s.message);
        } catch (const c10::Error &e) {
            outcome.kind = GenerationOutcome::Kind::Failed;
            outcome.message = tr("Generation failed: %1").arg(QString::fromStdString(e.what_without_backtrace()));
        } catch (const std::exception &e) {
            outcome.kind = GenerationOutcome::Kind::Failed;
            outcome.message = QString::fromLocal8Bit(e.what());
        }
        outcome.framesDone = done;
        QMetaObject::invokeMethod(
            this,
            [this, outcome] {
                wait();
                m_active = false;
                Q_EMIT finished(outcome);
            },
            Qt::QueuedConnection);
    });
    return true;
}

} // namespace ib
