#pragma once

// A workspace map of the maximum payload: mp_max (the paper's search, core/ocp/
// MaxPayloadSearch) for every cell of a plane grid of payload-point positions, the varied
// endpoint of the task (the goal, or the start) put there by inverse kinematics and the other
// endpoint kept as the project gives it. Every cell is its own problem, solved from its own
// cold start with no warm start from a neighbour, so a cell's number does not depend on the
// thread count, on the order the cells run in, or on which cells were skipped (resumed).

#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OptimalControlProblem.hpp"
#include "core/ocp/SpatialInverseKinematics.hpp"

#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace payload {

struct PlanarArm;

enum class MapVary { Goal, Start };  // which endpoint moves over the grid
// Which inverse-kinematics solution a cell takes. Nearest: the one nearest (Euclidean norm
// in joint space, rad) the fixed endpoint's configuration; for a two-link planar arm the
// nearer of the two elbow solutions (elbow up on a tie), otherwise what damped least squares
// reaches from it. ElbowUp / ElbowDown: two-link planar arms only.
enum class MapBranch { Nearest, ElbowUp, ElbowDown };

// Cell (ix, iz) sits at origin + a(ix)·u + b(iz)·v (m, world), a(ix) = a0 + (a1 − a0)·ix/(nx − 1)
// (ends included; a single cell at (a0 + a1)/2), b(iz) likewise. Cell index = iz·nx + ix.
struct MapGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();      // unit, world
  Eigen::Vector3d v = Eigen::Vector3d::UnitZ();      // unit, world
  double a0 = 0.0, a1 = 0.0;                         // m, along u
  double b0 = 0.0, b1 = 0.0;                         // m, along v
  int nx = 1, nz = 1;

  int cells() const { return nx * nz; }
  double a(int ix) const;
  double b(int iz) const;
  Eigen::Vector3d point(int ix, int iz) const;  // m, world
};

// "" when the grid is usable, else what is wrong with it (counts, non-finite numbers, a0 ≥ a1
// with more than one cell, axes of zero length or parallel).
std::string gridProblem(const MapGrid& grid);

// The grid frame of a planar arm: u, v its plane coordinates (world x and z for an arm turning
// about y), the plane through `through` (m, world: the fixed endpoint's payload point, so the
// grid keeps its offset along the joint axis). Ranges and counts are left to the caller.
MapGrid planarGridFrame(const PlanarArm& arm, const Eigen::Vector3d& through);

// m, world: the payload point at configuration q (rad, m).
Eigen::Vector3d payloadPointAt(const RobotModel& model, const Eigen::VectorXd& q);

// X1(0) when the goal varies, X1(tf) when the start does: the endpoint the grid keeps.
const Eigen::VectorXd& fixedEndpoint(const OptimalControlProblem& problem, MapVary vary);

struct MapOptions {
  MapVary vary = MapVary::Goal;
  MapBranch branch = MapBranch::Nearest;
  // Spatial arms (and planar ones with more than two links go through the planar damped least
  // squares of core/model/PlanarInverseKinematics). jointLimits and cancel are set from the
  // problem and the run; the rest (cap, tolerance 1e-6 m) is used as given.
  SpatialIkOptions ik;
  const std::atomic<bool>* cancel = nullptr;
};

struct MapCell {
  int index = 0, ix = 0, iz = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, world
  bool reachable = false;
  Eigen::VectorXd q;      // rad (m): the varied endpoint, when reachable
  std::string why;        // when not reachable
  double residual = 0.0;  // m, |payload point at q − point|
};

// The configuration of every cell. Planar arms (planarArmOf) use the planar inverse
// kinematics in their plane (a point off it is unreachable); other arms the spatial damped
// least squares from the fixed endpoint. Joint ranges count only when the problem enforces
// constraints.jointPosition. Never throws for an unreachable point; std::invalid_argument
// for a branch the arm does not have or a grid gridProblem refuses.
std::vector<MapCell> mapCells(const OptimalControlProblem& problem, const MapGrid& grid,
                              const MapOptions& options);

// The cell's problem: the base one with X1(tf) (or X1(0)) set to the cell's configuration.
OptimalControlProblem cellProblem(const OptimalControlProblem& base, const MapCell& cell, MapVary vary);

struct MapCellOutcome {
  bool computed = false;  // unreachable, or the search ran to an end other than a cancel
  bool found = false;
  double mpMax = 0.0;  // kg
  std::string status;  // the search's (MaxPayloadSearch), "" for an unreachable cell
  // How the search ended (MaxPayloadSearch's searchEnd: "fold", "limit", "unresolved"); ""
  // when nothing was found or the cell is unreachable. Not a column of the map's CSV.
  std::string searchEnd;
  int solves = 0;
  double time_s = 0.0;  // s, this cell's search
};

struct MapRunOptions {
  int threads = 1;  // searches at once (each then evaluates on one thread)
  const std::atomic<bool>* cancel = nullptr;
  std::vector<char> skip;  // per cell: nonzero = already known, not solved (empty: none)
  // Called by the worker after a cell's search, before `done` (e.g. a direct limit warm-started
  // from the search): runs in parallel with other cells. false: it was cancelled, the cell is
  // not computed.
  std::function<bool(const MapCell&, const OptimalControlProblem&, const PayloadSearchResult&)> afterSearch;
  // Called once per computed cell (unreachable ones first, from the calling thread; then from
  // the worker that finished it). Serialise inside if it prints or writes.
  std::function<void(const MapCell&, const MapCellOutcome&)> done;
};

// Every cell's outcome, in cell order; cells skipped, unreachable or cancelled have computed
// false / true / false respectively. The first exception a job throws is rethrown after
// every thread has joined.
std::vector<MapCellOutcome> runPayloadMap(const OptimalControlProblem& base,
                                          const std::vector<MapCell>& cells, MapVary vary,
                                          const PayloadSearchOptions& search, const MapRunOptions& options);

// The map's CSV: `cell,ix,iz,x,y,z,status,mp_max,search_status,solves,time_s` (+
// `mp_limit,limit_status` with the limit). Numbers in the shortest text that reads back to the
// same double; status `reachable` or `unreachable`; mp_max empty when none was found.
std::vector<std::string> mapCsvColumns(bool limit);
// A cell's fields, `extra` appended (the limit's two columns when the caller has them).
std::vector<std::string> mapCsvFields(const MapCell& cell, const MapCellOutcome& outcome,
                                      const std::vector<std::string>& extra = {});
std::string joinCsv(const std::vector<std::string>& fields);  // comma-separated, no newline

// The cells of an earlier run's CSV (complete or partial) of the same grid: per cell index its
// fields. A last line without its newline (a run stopped while writing it) is dropped and
// `truncated` set. Lines starting with '#' are comments and skipped. Throws std::runtime_error
// naming the line for a header of other columns, a malformed line, a cell index outside the
// grid, or a cell whose position or reachability is not this grid's (another grid, project or branch). A cell given twice keeps its first line.
std::map<int, std::vector<std::string>> readMapCsv(const std::string& text, const std::vector<MapCell>& cells,
                                                   bool limit, bool* truncated = nullptr);

// The shortest decimal text of x that reads back to x ("nan", "inf" as such).
std::string shortestText(double x);

}  // namespace payload
