#include <cstdio>
int main() { std::puts("armando"); return 0; }
