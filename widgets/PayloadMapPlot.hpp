#pragma once

// The payload map's picture: a Qwt spectrogram of mp_max (kg) over the grid's plane
// coordinates (m), one flat-coloured rectangle per cell, the colour bar in kg on the right
// axis, a contour line at a chosen payload (drawn on the bilinear interpolation between cell
// centres, unreachable cells counting as 0 kg), and marks over the cells: hatched where the
// inverse kinematics found no configuration, a cross where the search did not end cleanly
// (no payload found, a time or iteration cap), a ring where mp_max is only a lower bound
// (search_end "unresolved"). A tooltip gives each cell's figures; a click emits cellClicked.

#include "core/ocp/PayloadMap.hpp"

#include <qwt_plot.h>

#include <QPolygonF>
#include <QString>

#include <memory>
#include <vector>

class QwtPlotPicker;
class QwtPlotRescaler;

namespace payload::widgets {

class MapSpectrogram;
class MapMarksItem;
struct MapValues;

class PayloadMapPlot : public QwtPlot {
  Q_OBJECT
 public:
  enum class Mark {
    Pending,      // not computed (yet)
    Unreachable,  // no configuration puts the payload point there
    Solved,       // the search ended cleanly: "found", at a fold or the arm's limit
    LowerBound,   // found, but search_end "unresolved": the arm may carry more
    Stopped,      // the search did not end cleanly (no payload, a time or iteration cap)
  };

  explicit PayloadMapPlot(QWidget* parent = nullptr);
  ~PayloadMapPlot() override;

  // A new grid, every cell pending; axis titles in metres.
  void setGrid(const MapGrid& grid, const QString& xTitle, const QString& yTitle);
  // mp: kg, NaN when the cell has no payload to colour. The replot is batched (≤ 1 per 50 ms).
  void setCell(int index, Mark mark, double mp, const QString& toolTip);
  void setContourLevel(double mp);  // kg; ≤ 0: no contour line
  double contourLevel() const { return contour_; }

  int cells() const;
  Mark mark(int index) const;
  double value(int index) const;  // kg, NaN when none
  // The cell under a point of the plot's coordinates (m) / a canvas pixel; −1 outside.
  int cellAt(const QPointF& point) const;
  int cellAtPixel(const QPoint& pixel) const;
  QPoint pixelOfCell(int index) const;  // canvas coordinates of the cell's centre
  QString toolTipAt(const QPoint& pixel) const;
  // The contour line as segments (pairs of points, m) computed on a raster × raster grid
  // over the map, as the plot draws it (there on the canvas's pixels); empty with no level.
  QPolygonF contourSegments(int raster = 200) const;
  // The colour bar's range (kg).
  double colourMax() const;
  void replotNow();

 signals:
  void cellClicked(int index);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void scheduleReplot();
  void updateScales();

  std::shared_ptr<MapValues> values_;
  MapSpectrogram* spectrogram_;
  MapMarksItem* marks_;
  QwtPlotPicker* picker_;
  QwtPlotRescaler* rescaler_;
  std::vector<QString> tips_;
  double contour_ = 0.0;  // kg
  bool replotPending_ = false;
};

}  // namespace payload::widgets
