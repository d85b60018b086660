// Linked with one core library taken whole and nothing above it (cmake/PayloadLayers.cmake):
// the link fails when that library calls into an area it may not use.
int main() { return 0; }
