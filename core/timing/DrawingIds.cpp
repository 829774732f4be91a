#include "timing/DrawingIds.h"

#include "timing/Timesheet.h"

#include <cctype>
#include <set>

namespace ib {

namespace {

// The number at the end of a file name's stem ("A0012" → "12"), or "".
std::string trailingNumber(const std::string &stem)
{
    size_t end = stem.size();
    size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1])))
        --begin;
    if (begin == end)
        return {};
    std::string digits = stem.substr(begin);
    const size_t nonZero = digits.find_first_not_of('0');
    return nonZero == std::string::npos ? std::string("0") : digits.substr(nonZero);
}

// "005" → "5"; anything but plain digits unchanged.
std::string normalizedId(const std::string &id)
{
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        return id;
    const size_t nonZero = id.find_first_not_of('0');
    return nonZero == std::string::npos ? std::string("0") : id.substr(nonZero);
}

} // namespace

DrawingIds::DrawingIds(const std::vector<std::filesystem::path> &files)
{
    const int n = int(files.size());
    std::vector<std::string> numbers;
    std::set<std::string> distinct;
    for (const auto &file : files) {
        numbers.push_back(trailingNumber(file.stem().string()));
        distinct.insert(numbers.back());
    }
    const bool useNumbers = n > 0 && int(distinct.size()) == n && !distinct.count(std::string());
    for (int i = 0; i < n; ++i) {
        const std::string id = useNumbers ? numbers[size_t(i)] : drawingIdForIndex(i);
        m_names.push_back(id);
        m_index[id] = i;
    }
    for (int i = 0; i < n; ++i)
        m_index.emplace(files[size_t(i)].stem().string(), i);
}

int DrawingIds::indexFor(const std::string &id) const
{
    auto it = m_index.find(normalizedId(id));
    if (it == m_index.end())
        it = m_index.find(id);
    return it == m_index.end() ? -1 : it->second;
}

std::string DrawingIds::idFor(int index) const
{
    return index >= 0 && index < count() ? m_names[size_t(index)] : std::string();
}

} // namespace ib
