#pragma once

// The arm at one instant: its visual meshes (core's loadVisuals; flat-shaded triangles,
// painter's algorithm) or a stick figure where a body has none, drawn by QPainter with an
// orthographic projection. Starts looking along the world y axis (the two-link arm's plane
// is x–z); drag to rotate, wheel to zoom, double-click to reset. For a spatial (non-planar)
// arm it hosts an ArmView3D (OpenGL) filling it when OpenGL is available (openGlAvailable),
// and falls back to this drawing, from an oblique view, when it is not or when the 3-D
// view's initialisation fails: the app never depends on OpenGL.

#include "core/model/Mesh.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <QWidget>

#include <memory>
#include <vector>

namespace payload::widgets {

class ArmGeometry;
class ArmView3D;

class ArmView : public QWidget {
  Q_OBJECT
 public:
  explicit ArmView(QWidget* parent = nullptr);
  void setArm(std::shared_ptr<const ArmGeometry> arm, std::vector<LinkVisual> visuals);
  void setConfiguration(const Eigen::VectorXd& q);  // rad
  void setStale(bool stale);
  void setCaption(const QString& caption);
  int drawnTriangles() const;
  // Whether the 3-D OpenGL view is the one showing; why not (planar arm, no OpenGL, …).
  bool usingOpenGL() const;
  QString fallbackReason() const { return fallbackReason_; }
  QSize sizeHint() const override { return {320, 280}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  Eigen::Matrix3d view() const;
  void resetView();
  void useFallback(const QString& why);

  ArmView3D* gl_ = nullptr;
  bool glFailed_ = false;
  QString fallbackReason_;
  bool planar_ = true;
  std::shared_ptr<const ArmGeometry> arm_;
  std::vector<LinkVisual> visuals_;
  std::vector<bool> bodyHasMesh_;
  Eigen::VectorXd q_;
  double yaw_ = 0.0, pitch_ = 0.0, zoom_ = 1.0;  // rad, rad, ×
  QPoint lastMouse_;
  bool stale_ = false;
  QString caption_;
  int drawnTriangles_ = 0;
  double reach_ = 1.0;  // m, for the default scale
};

}  // namespace payload::widgets
