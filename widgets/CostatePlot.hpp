#pragma once

// Costates λ1(t), λ2(t) of the Hamiltonian system (Eq. 13–14) of the current run.

#include "widgets/TimePlot.hpp"

namespace payload::widgets {

class CostatePlot : public TimePlot {
  Q_OBJECT
 public:
  explicit CostatePlot(QWidget* parent = nullptr);

 protected:
  void rebuild(const PlotRuns& runs) override;
};

}  // namespace payload::widgets
