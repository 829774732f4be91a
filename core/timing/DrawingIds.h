#pragma once
// How a timesheet's cells find a cut's drawings. A sheet names drawings
// ("3", "3a"); a cut is a folder of files in natural order. The ids are the
// numbers at the end of the file names when every file has a distinct one
// (A0002.png, A0005.png → "2", "5"; "005" finds "5" too), else the position
// in file order ("1".."n", as Timesheet::onRhythm numbers them). File stems
// ("A0002") work as ids as well.
//
// Thread safety: a plain value; const member functions are reentrant.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ib {

class DrawingIds {
public:
    DrawingIds() = default;
    explicit DrawingIds(const std::vector<std::filesystem::path> &files);

    // Drawing index of an id, −1 when the cut has no such drawing.
    int indexFor(const std::string &id) const;
    // The id the cut's drawing `index` has on the sheet ("" outside the cut).
    std::string idFor(int index) const;
    int count() const { return int(m_names.size()); }

private:
    std::map<std::string, int> m_index;
    std::vector<std::string> m_names;
};

} // namespace ib
