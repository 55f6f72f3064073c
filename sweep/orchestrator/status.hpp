#pragma once
// `amoeba status`: what a sweep database says about its points, read without the lock, and
// what squeue says about those in Slurm tasks.
#include <filesystem>
#include <iosfwd>

namespace amoeba::sweep {

void print_status(const std::filesystem::path& db, std::ostream& out);

}  // namespace amoeba::sweep
