#pragma once

// The arm in 3-D through OpenGL (QOpenGLWidget, one small shader, flat-shaded triangles):
// the visual meshes where a body has them, boxes along the chain (a stick figure) where it
// has none, joints and the payload as small cubes, a ground grid. Mouse: drag to orbit,
// wheel to zoom, double-click to reset. ArmView hosts it for spatial arms when OpenGL is
// available and falls back to its QPainter drawing when not (see openGlAvailable).

#include "core/model/Mesh.hpp"

#include <Eigen/Core>

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>

#include <memory>
#include <vector>

class QLabel;

namespace payload::widgets {

class ArmGeometry;

// Whether an OpenGL context can be created and made current here (cached after the first
// call). False on the offscreen and minimal platforms, with PAYLOAD_NO_OPENGL set, or when
// QOpenGLContext::create / makeCurrent on a QOffscreenSurface fails; `why` says which.
bool openGlAvailable(QString* why = nullptr);

class ArmView3D : public QOpenGLWidget, protected QOpenGLFunctions {
  Q_OBJECT
 public:
  explicit ArmView3D(QWidget* parent = nullptr);
  ~ArmView3D() override;
  void setArm(std::shared_ptr<const ArmGeometry> arm, std::vector<LinkVisual> visuals);
  void setConfiguration(const Eigen::VectorXd& q);  // rad
  void setStale(bool stale);
  void setCaption(const QString& caption);
  int drawnTriangles() const { return drawnTriangles_; }

 signals:
  // The context or the shader failed at initialisation: the host switches to its fallback.
  void failed(const QString& why);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  void resetView();

  std::shared_ptr<const ArmGeometry> arm_;
  std::vector<LinkVisual> visuals_;
  std::vector<bool> bodyHasMesh_;
  Eigen::VectorXd q_;
  bool stale_ = false;
  QLabel* caption_;
  double yaw_ = 0.0, pitch_ = 0.0, zoom_ = 1.0;  // rad, rad, ×
  double reach_ = 1.0;                           // m
  QPoint lastMouse_;
  QOpenGLShaderProgram program_;
  QOpenGLBuffer buffer_;
  bool ready_ = false;
  int drawnTriangles_ = 0;
};

}  // namespace payload::widgets
