// Test fixture: writes a small sweep directory in the layout `glassbench sweep` writes
// (results.json, ref/, points/, charts/, budget.json, fit.json) from synthetic images, so the
// report can be tested without rendering. Depends on the scene and experiments libraries.
#pragma once

#include <string>
#include <vector>

namespace glassbench::test {

struct ReportFixture {
    std::string dir;                        // the sweep directory
    std::vector<std::string> methods;       // every method, in row order of first appearance
    std::vector<std::string> images;        // every image file results.json references (relative)
    int rows = 0;                           // rows in results.json
    int hdr_images = 0;                     // distinct reference + approximation files
    int size = 0;                           // width = height of the synthetic images, pixels
};

// Writes the fixture into `dir` (which must exist and be empty).
ReportFixture write_report_fixture(const std::string& dir);

// Writes a budget directory in the layout `glassbench budget -o DIR` writes (budget.json with
// steps, residual, fixes and orders; charts/05_error_budget*; orders/*.png) into `dir`, from
// made-up errors, and returns budget.json's text. With `spectral` N > 0 the steps end as a
// dispersive glass's do: "per-channel paths" (an RGB truth) and "three wavelengths -> spectrum (N
// wavelengths)" (truth.spectral N), each with its images under budget/.
std::string write_budget_fixture(const std::string& dir, int spectral = 0);

}  // namespace glassbench::test
