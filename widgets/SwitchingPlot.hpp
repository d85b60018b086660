#pragma once

// The control law at work (Eq. 21–23): the switching functions −R⁻¹Zᵀλ2 against U±, so the
// saturated arcs show where a switching function leaves the band; and the Hamiltonian H(t)
// (Eq. 12) on the right axis, constant along an exact extremal of this autonomous problem:
// its spread is a check of the solution shown in the title.

#include "widgets/TimePlot.hpp"

namespace payload::widgets {

class SwitchingPlot : public TimePlot {
  Q_OBJECT
 public:
  explicit SwitchingPlot(QWidget* parent = nullptr);
  double hamiltonianSpread() const { return spread_; }  // max H − min H of the current run

 protected:
  void rebuild(const PlotRuns& runs) override;
  // The left axis spans the torque band (±1.5 max |U±|): a switching function far outside
  // it only says "saturated", and would flatten the band to a line.
  void resetZoom() override;

 private:
  double spread_ = 0.0;
  double band_ = 0.0;  // N·m, max |U±| of the current run
};

}  // namespace payload::widgets
