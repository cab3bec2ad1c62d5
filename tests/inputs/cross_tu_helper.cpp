// Helper for tests/analyzer/frontend/cross_tu.cpp: defined in a second translation unit.
double scaled(double x) { return 0.25 * x; }
