// Writes a model file without its optimizer's state (a third of the size):
// the weights, settings and check figures a start model needs, for a model
// shipped with the app (resources/models/, made by
// tools/quality-lab/pretrain_line_model.sh). A stripped model can be
// started from, not resumed.
//
//   strip-model IN OUT

#include "training/Checkpoint.h"

#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::cerr << "usage: strip-model IN OUT\n";
        return 2;
    }
    auto checkpoint = ib::Checkpoint::read(argv[1]);
    if (!checkpoint.ok()) {
        std::cerr << checkpoint.status().message << "\n";
        return 1;
    }
    auto net = checkpoint->restoreModel(torch::kCPU);
    if (!net.ok()) {
        std::cerr << net.status().message << "\n";
        return 1;
    }
    const ib::Status saved = ib::saveCheckpoint(argv[2], *net, nullptr, checkpoint->info());
    if (!saved.ok()) {
        std::cerr << saved.message << "\n";
        return 1;
    }
    return 0;
}
