// libFuzzer target: the .ibproj project reader (parseProject) and the
// training settings stored in it. Hostile files (wrong types, huge numbers,
// deep nesting) must be refused with a message, never crash.
#include "project/Project.h"
#include "training/TrainingSettings.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), int(size));
    const auto project = ib::parseProject(bytes, "/fuzz/cut.ibproj");
    if (!project.ok()) {
        if (project.status().message.empty())
            __builtin_trap();
        return 0;
    }
    std::string error;
    (void)project->trainingSettings(&error);
    // A project that loads must save and load again.
    const auto json = ib::projectToJson(*project, "/fuzz/cut.ibproj");
    if (!json.ok())
        return 0;
    if (!ib::parseProject(*json, "/fuzz/cut.ibproj").ok())
        __builtin_trap();
    return 0;
}
