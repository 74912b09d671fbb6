// What a run's summary.json says of its own trustworthiness: which fields are
// measurements (left out of a run that did not finish) and the quality flags of issue
// #34 item 4 (summary.json "warnings"; the study and calibrate leave flagged runs out of
// their fits).
#pragma once
#include <string>

#include "engine/io/summary_json.hpp"
#include "specimens/genesis.hpp"
#include "tools/scene/scene.hpp"

namespace bpm::cli {

// A strength, modulus, strain at peak or crack threshold: what an interrupted or failed
// run never reports.
bool is_measurement(const std::string& key);

// Appends the run's quality flags to out.warnings: energy closure above 1e-2, a completed
// test with under 1% of its bonds broken, a genesis servo (or the stress at bonding)
// more than 10% from its target, more than 0.1% of the bonds broken by the release from
// the vessel, a specimen under 10 mean particle diameters across (docs/physics.md
// "Moduli and crack thresholds").
void add_quality_warnings(SummaryFields& out, const scene::Scene& s, const GenesisReport& g);

}  // namespace bpm::cli
