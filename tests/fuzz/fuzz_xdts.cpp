// libFuzzer target: the XDTS timesheet reader (parseXdts). A sheet it
// accepts must also write back and read again to the same timing — the
// round trip CLIP STUDIO PAINT and OpenToonz files go through in the app.
#include "timing/Xdts.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), int(size));
    const auto sheet = ib::parseXdts(bytes, "fuzz.xdts");
    if (!sheet.ok()) {
        if (sheet.status().message.empty())
            __builtin_trap();
        return 0;
    }
    const auto written = ib::xdtsBytes(*sheet);
    if (!written.ok())
        return 0; // a sheet may be readable yet outside what we write (e.g. drawing names)
    const auto again = ib::parseXdts(*written, "fuzz.xdts");
    if (!again.ok())
        __builtin_trap();
    if (again->duration != sheet->duration || again->columns.size() != sheet->columns.size())
        __builtin_trap();
    for (size_t c = 0; c < sheet->columns.size(); ++c)
        if (again->columns[c].cells != sheet->columns[c].cells)
            __builtin_trap();
    return 0;
}
