// The desktop application; everything lives in the gui library.
#include "Application.h"

int main(int argc, char **argv) { return ib::runStudio(argc, argv); }
