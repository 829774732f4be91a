#include "generation/SheetGeneration.h"

#include "net/CpuMemory.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <algorithm>
#include <set>
#include <tuple>

namespace ib {

namespace {
struct SheetGenerationText {
    Q_DECLARE_TR_FUNCTIONS(Generation)
};
} // namespace

bool sheetGeneratesWholeSequence(const Timesheet &sheet) { return !sheet.hasTicks(); }

int sequenceFrameFor(int factor, int from, int to, int quarter)
{
    if (factor <= 0 || to != from + 1 || (quarter * factor) % 4 != 0)
        return -1;
    return from * factor + quarter * factor / 4;
}

std::filesystem::path resultFileFor(const std::filesystem::path &folder, int factor, int from, int to, int quarter,
                                    const std::string &extension)
{
    const int frame = sequenceFrameFor(factor, from, to, quarter);
    if (frame >= 0)
        return folder / frameFileName(frame, extension);
    return folder / "extra" / (std::to_string(from + 1) + "_" + std::to_string(to + 1) + "_" + std::to_string(quarter) + extension);
}

Result<SheetNeeds> sheetInbetweens(const Timesheet &sheet, int factor, const DrawingIds &ids, bool beyondSequence)
{
    auto pairs = inbetweenPairs(sheet, factor);
    if (!pairs.ok())
        return pairs.status();
    SheetNeeds needs;
    std::set<std::tuple<int, int, int>> seen;
    std::set<std::string> unknown;
    for (const InbetweenPair &pair : *pairs) {
        const int from = ids.indexFor(pair.from);
        const int to = ids.indexFor(pair.to);
        if (from < 0 || to < 0) {
            for (const std::string *id : {&pair.from, &pair.to})
                if (ids.indexFor(*id) < 0 && unknown.insert(*id).second)
                    needs.unknownDrawings.push_back(*id);
            continue;
        }
        SheetInbetween item{from, to, 2, {}};
        for (double f : pair.fractions) {
            const int q = quarterOf(f);
            if ((beyondSequence && sequenceFrameFor(factor, from, to, q) >= 0) || !seen.insert({from, to, q}).second)
                continue;
            item.quarters.push_back(q);
            if (q != 2)
                item.factor = 4;
        }
        std::sort(item.quarters.begin(), item.quarters.end());
        if (!item.quarters.empty())
            needs.inbetweens.push_back(std::move(item));
    }
    return needs;
}

Status makeSheetInbetweens(const Cut &cut, Interpolator &interpolator, const std::vector<SheetInbetween> &needs,
                           const CancelToken *cancel,
                           const std::function<Status(size_t item, size_t quarter, const cv::Mat &image)> &take)
{
    const CpuMemoryJobScope memoryScope;
    for (size_t i = 0; i < needs.size(); ++i) {
        const SheetInbetween &need = needs[i];
        if (cancel && cancel->cancelled())
            return Status::cancelled(toStd(SheetGenerationText::tr("Generation cancelled")));
        auto between = inbetweensOfDrawings(cut, interpolator, need.from, need.to, need.factor);
        if (!between.ok())
            return between.status();
        for (size_t k = 0; k < need.quarters.size(); ++k) {
            const int q = need.quarters[k];
            const cv::Mat &image = need.factor == 2 ? between->front() : (*between)[size_t(q - 1)];
            Status s = take(i, k, image);
            if (!s.ok())
                return s;
        }
    }
    return Status::success();
}

} // namespace ib
