#pragma once

// Joint velocities q̇(t) (the paper's Figs. 5 and 7).

#include "widgets/TimePlot.hpp"

namespace payload::widgets {

class VelocityPlot : public TimePlot {
  Q_OBJECT
 public:
  explicit VelocityPlot(QWidget* parent = nullptr);

 protected:
  void rebuild(const PlotRuns& runs) override;
};

}  // namespace payload::widgets
