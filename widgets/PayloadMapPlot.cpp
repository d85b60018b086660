#include "widgets/PayloadMapPlot.hpp"

#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_item.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_rescaler.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_raster_data.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>

#include <QEvent>
#include <QHelpEvent>
#include <QPainter>
#include <QPolygonF>
#include <QTimer>
#include <QToolTip>

#include <algorithm>
#include <cmath>
#include <limits>

namespace payload::widgets {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The cells as the raster items read them: centres a0 + ix·da, b0 + iz·db (m); per cell the
// colour value (kg, NaN: none) and the contour value (kg; unreachable and payload-less cells
// 0, pending ones NaN so no line runs through them).
struct MapValues {
  int nx = 1, nz = 1;
  double a0 = 0.0, da = 1.0, b0 = 0.0, db = 1.0;  // m
  std::vector<double> colour, contour;             // kg
  std::vector<PayloadMapPlot::Mark> marks;
  double zMax = 0.0;  // kg, the largest colour value so far (the colour bar's top; 1 kg while 0)

  int index(double a, double b) const {
    const long ix = std::lround((a - a0) / da), iz = std::lround((b - b0) / db);
    if (!std::isfinite(a) || !std::isfinite(b) || ix < 0 || iz < 0 || ix >= nx || iz >= nz) return -1;
    return static_cast<int>(iz * nx + ix);
  }
};

namespace {

// Flat per cell (nearest centre) for the image; bilinear between centres for the contour.
class CellRaster : public QwtRasterData {
 public:
  CellRaster(std::shared_ptr<const MapValues> values, bool bilinear)
      : values_(std::move(values)), bilinear_(bilinear) {}

  QwtInterval interval(Qt::Axis axis) const override {
    const MapValues& m = *values_;
    if (axis == Qt::XAxis) return QwtInterval(m.a0 - 0.5 * m.da, m.a0 + (m.nx - 0.5) * m.da);
    if (axis == Qt::YAxis) return QwtInterval(m.b0 - 0.5 * m.db, m.b0 + (m.nz - 0.5) * m.db);
    return QwtInterval(0.0, m.zMax > 0 ? m.zMax : 1.0);
  }

  double value(double x, double y) const override {
    const MapValues& m = *values_;
    if (!bilinear_) {
      const int i = m.index(x, y);
      return i < 0 ? kNaN : m.colour[static_cast<size_t>(i)];
    }
    // Bilinear in the cell-centre lattice, clamped to its hull.
    const double fx = std::clamp((x - m.a0) / m.da, 0.0, static_cast<double>(m.nx - 1));
    const double fz = std::clamp((y - m.b0) / m.db, 0.0, static_cast<double>(m.nz - 1));
    const int ix = std::min(static_cast<int>(fx), std::max(m.nx - 2, 0));
    const int iz = std::min(static_cast<int>(fz), std::max(m.nz - 2, 0));
    const int jx = std::min(ix + 1, m.nx - 1), jz = std::min(iz + 1, m.nz - 1);
    const double tx = fx - ix, tz = fz - iz;
    auto v = [&](int cx, int cz) { return m.contour[static_cast<size_t>(cz * m.nx + cx)]; };
    return (1 - tz) * ((1 - tx) * v(ix, iz) + tx * v(jx, iz)) + tz * ((1 - tx) * v(ix, jz) + tx * v(jx, jz));
  }

 private:
  std::shared_ptr<const MapValues> values_;
  bool bilinear_;
};

QwtLinearColorMap* payloadColours() {
  // A perceptually ordered dark-blue → yellow ramp: more payload reads brighter.
  auto* map = new QwtLinearColorMap(QColor(68, 1, 84), QColor(253, 231, 37));
  map->addColorStop(0.25, QColor(59, 82, 139));
  map->addColorStop(0.5, QColor(33, 145, 140));
  map->addColorStop(0.75, QColor(94, 201, 98));
  return map;
}

}  // namespace

// The spectrogram, its contour lines taken from the bilinear raster instead of the flat one.
class MapSpectrogram : public QwtPlotSpectrogram {
 public:
  explicit MapSpectrogram(const std::shared_ptr<MapValues>& values) : contour_(values, true) {}

  // The line segments (pairs of points, m) at `level` over the grid on a raster of n × n.
  QPolygonF segments(double level, int n) const {
    const QwtInterval a = contour_.interval(Qt::XAxis), b = contour_.interval(Qt::YAxis);
    const QRectF rect(a.minValue(), b.minValue(), a.width(), b.width());
    const auto lines = contour_.contourLines(rect, QSize(n, n), {level}, QwtRasterData::IgnoreAllVerticesOnLevel);
    return lines.value(level);
  }

 protected:
  QwtRasterData::ContourLines renderContourLines(const QRectF& rect, const QSize& raster) const override {
    return contour_.contourLines(rect, raster, contourLevels(), QwtRasterData::IgnoreAllVerticesOnLevel);
  }

 private:
  CellRaster contour_;
};

// The marks over the cells (hatch, cross, ring), in the canvas's pixels.
class MapMarksItem : public QwtPlotItem {
 public:
  explicit MapMarksItem(std::shared_ptr<const MapValues> values) : values_(std::move(values)) { setZ(20.0); }
  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 41; }

  void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF&) const override {
    const MapValues& m = *values_;
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, true);
    for (int iz = 0; iz < m.nz; ++iz) {
      for (int ix = 0; ix < m.nx; ++ix) {
        const auto mark = m.marks[static_cast<size_t>(iz * m.nx + ix)];
        if (mark == PayloadMapPlot::Mark::Solved || mark == PayloadMapPlot::Mark::Pending) continue;
        const double a = m.a0 + ix * m.da, b = m.b0 + iz * m.db;
        const QRectF cell = QRectF(QPointF(xMap.transform(a - 0.5 * m.da), yMap.transform(b + 0.5 * m.db)),
                                   QPointF(xMap.transform(a + 0.5 * m.da), yMap.transform(b - 0.5 * m.db)))
                                .normalized();
        const double r = 0.22 * std::min(cell.width(), cell.height());
        const QPointF c = cell.center();
        if (mark == PayloadMapPlot::Mark::Unreachable) {
          painter->fillRect(cell, QColor(236, 236, 236));
          painter->fillRect(cell, QBrush(QColor(110, 110, 110), Qt::BDiagPattern));
        } else if (mark == PayloadMapPlot::Mark::Stopped) {
          painter->setPen(QPen(QColor(200, 30, 30), 2.0));
          painter->drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
          painter->drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
        } else {  // LowerBound
          painter->setPen(QPen(Qt::white, 2.0));
          painter->setBrush(Qt::NoBrush);
          painter->drawEllipse(c, r, r);
        }
      }
    }
    painter->restore();
  }

 private:
  std::shared_ptr<const MapValues> values_;
};

PayloadMapPlot::PayloadMapPlot(QWidget* parent) : QwtPlot(parent), values_(std::make_shared<MapValues>()) {
  setCanvasBackground(Qt::white);
  setAxisMaxMajor(QwtAxis::XBottom, 5);
  setAxisMaxMajor(QwtAxis::YLeft, 6);
  spectrogram_ = new MapSpectrogram(values_);
  spectrogram_->setData(new CellRaster(values_, false));
  spectrogram_->setColorMap(payloadColours());
  spectrogram_->setDisplayMode(QwtPlotSpectrogram::ImageMode, true);
  spectrogram_->setDisplayMode(QwtPlotSpectrogram::ContourMode, false);
  spectrogram_->setDefaultContourPen(QPen(Qt::black, 2.0));
  spectrogram_->attach(this);
  marks_ = new MapMarksItem(values_);
  marks_->attach(this);

  setAxisVisible(QwtAxis::YRight, true);
  setAxisTitle(QwtAxis::YRight, tr("mp_max [kg]"));
  QwtScaleWidget* bar = axisWidget(QwtAxis::YRight);
  bar->setColorBarEnabled(true);
  bar->setColorBarWidth(14);

  picker_ = new QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOff,
                              canvas());
  picker_->setStateMachine(new QwtPickerClickPointMachine);
  connect(picker_, qOverload<const QPointF&>(&QwtPlotPicker::selected), this, [this](const QPointF& p) {
    const int cell = cellAt(p);
    if (cell >= 0) emit cellClicked(cell);
  });
  // Metres on both axes at one scale: the workspace keeps its shape in any dock size.
  rescaler_ = new QwtPlotRescaler(canvas(), QwtAxis::XBottom, QwtPlotRescaler::Fitting);
  rescaler_->setAspectRatio(1.0);
  rescaler_->setAspectRatio(QwtAxis::YRight, 0.0);  // the colour bar's kg: not a length
  rescaler_->setAspectRatio(QwtAxis::XTop, 0.0);
  rescaler_->setExpandingDirection(QwtPlotRescaler::ExpandBoth);
  canvas()->setMouseTracking(true);
  canvas()->installEventFilter(this);
  MapGrid empty;
  setGrid(empty, tr("x [m]"), tr("z [m]"));
}

PayloadMapPlot::~PayloadMapPlot() = default;

void PayloadMapPlot::setGrid(const MapGrid& grid, const QString& xTitle, const QString& yTitle) {
  MapValues& m = *values_;
  m.nx = std::max(grid.nx, 1);
  m.nz = std::max(grid.nz, 1);
  m.a0 = grid.a(0);
  m.b0 = grid.b(0);
  // m: the cell pitch; a single cell along an axis spans its extent (0.1 m when that is 0).
  const double spanA = grid.a1 - grid.a0, spanB = grid.b1 - grid.b0;
  m.da = m.nx > 1 ? spanA / (m.nx - 1) : (spanA > 0 ? spanA : 0.1);
  m.db = m.nz > 1 ? spanB / (m.nz - 1) : (spanB > 0 ? spanB : 0.1);
  const size_t n = static_cast<size_t>(m.nx) * static_cast<size_t>(m.nz);
  m.colour.assign(n, kNaN);
  m.contour.assign(n, kNaN);
  m.marks.assign(n, Mark::Pending);
  tips_.assign(n, QString());
  m.zMax = 0.0;
  setAxisTitle(QwtAxis::XBottom, xTitle);
  setAxisTitle(QwtAxis::YLeft, yTitle);
  const QwtInterval ia = spectrogram_->data()->interval(Qt::XAxis), ib = spectrogram_->data()->interval(Qt::YAxis);
  setAxisScale(QwtAxis::XBottom, ia.minValue(), ia.maxValue());
  setAxisScale(QwtAxis::YLeft, ib.minValue(), ib.maxValue());
  rescaler_->setIntervalHint(QwtAxis::XBottom, ia);
  rescaler_->setIntervalHint(QwtAxis::YLeft, ib);
  rescaler_->rescale();
  updateScales();
  replotNow();
}

void PayloadMapPlot::setCell(int index, Mark mark, double mp, const QString& toolTip) {
  MapValues& m = *values_;
  if (index < 0 || index >= cells()) return;
  const auto i = static_cast<size_t>(index);
  m.marks[i] = mark;
  m.colour[i] = mark == Mark::Unreachable ? kNaN : mp;
  m.contour[i] = mark == Mark::Pending ? kNaN : (std::isfinite(mp) ? mp : 0.0);
  tips_[i] = toolTip;
  // A cell's value is set once per run: the largest so far only grows.
  if (std::isfinite(m.colour[i]) && m.colour[i] > m.zMax) {
    m.zMax = m.colour[i];
    updateScales();
  }
  scheduleReplot();
}

void PayloadMapPlot::setContourLevel(double mp) {
  contour_ = mp;
  spectrogram_->setContourLevels(mp > 0 ? QList<double>{mp} : QList<double>{});
  spectrogram_->setDisplayMode(QwtPlotSpectrogram::ContourMode, mp > 0);
  scheduleReplot();
}

int PayloadMapPlot::cells() const { return static_cast<int>(values_->marks.size()); }

PayloadMapPlot::Mark PayloadMapPlot::mark(int index) const {
  return index >= 0 && index < cells() ? values_->marks[static_cast<size_t>(index)] : Mark::Pending;
}

double PayloadMapPlot::value(int index) const {
  return index >= 0 && index < cells() ? values_->colour[static_cast<size_t>(index)] : kNaN;
}

int PayloadMapPlot::cellAt(const QPointF& point) const { return values_->index(point.x(), point.y()); }

int PayloadMapPlot::cellAtPixel(const QPoint& pixel) const {
  return cellAt(QPointF(invTransform(QwtAxis::XBottom, pixel.x()), invTransform(QwtAxis::YLeft, pixel.y())));
}

QPoint PayloadMapPlot::pixelOfCell(int index) const {
  const MapValues& m = *values_;
  if (index < 0 || index >= cells()) return QPoint(-1, -1);
  const double a = m.a0 + (index % m.nx) * m.da, b = m.b0 + (index / m.nx) * m.db;
  return QPoint(static_cast<int>(std::lround(transform(QwtAxis::XBottom, a))),
                static_cast<int>(std::lround(transform(QwtAxis::YLeft, b))));
}

QString PayloadMapPlot::toolTipAt(const QPoint& pixel) const {
  const int cell = cellAtPixel(pixel);
  return cell < 0 ? QString() : tips_[static_cast<size_t>(cell)];
}

QPolygonF PayloadMapPlot::contourSegments(int raster) const {
  return contour_ > 0 ? spectrogram_->segments(contour_, raster) : QPolygonF();
}

double PayloadMapPlot::colourMax() const { return values_->zMax > 0 ? values_->zMax : 1.0; }

bool PayloadMapPlot::eventFilter(QObject* watched, QEvent* event) {
  if (watched == canvas() && event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString tip = toolTipAt(help->pos());
    if (tip.isEmpty())
      QToolTip::hideText();
    else
      QToolTip::showText(help->globalPos(), tip, canvas());
    return true;
  }
  return QwtPlot::eventFilter(watched, event);
}

void PayloadMapPlot::updateScales() {
  // The colour bar from 0 kg to the largest mp_max so far (1 kg before any).
  const double top = values_->zMax > 0 ? values_->zMax : 1.0;
  axisWidget(QwtAxis::YRight)->setColorMap(QwtInterval(0.0, top), payloadColours());
  setAxisScale(QwtAxis::YRight, 0.0, top);
}

void PayloadMapPlot::scheduleReplot() {
  if (replotPending_) return;
  replotPending_ = true;
  QTimer::singleShot(50, this, [this] { replotNow(); });
}

void PayloadMapPlot::replotNow() {
  replotPending_ = false;
  spectrogram_->itemChanged();
  replot();
}

}  // namespace payload::widgets
