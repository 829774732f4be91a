#pragma once
// Start-up of the desktop application: identity, translations, the
// command line (`inbetween-studio [PATH] [--threads N]`), LibTorch's thread
// count, and the main window. main() only calls runStudio().
//
// Threads: LibTorch's intra-op thread count is set once, here, before any
// tensor work. The default is the physical core count minus one (at least
// one): training and generation then leave a core to the GUI thread and the
// frame cache's decoder, so playback and scrubbing stay smooth while a model
// trains. On a 2-core machine that means one compute thread. --threads N
// (or IB_THREADS) overrides it.

namespace ib {

// QSettings key of the interface language chosen in Preferences: "" follows
// the system locale, otherwise a locale name ("en", "ja"). Read at start-up.
inline constexpr const char kLanguageSetting[] = "language";

// Physical cores − 1, at least 1.
int defaultComputeThreads();

int runStudio(int argc, char **argv);

} // namespace ib
