#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "Figures.h"

namespace {

using fovea::CameraModel;
using fovea::GridGeometry;
using fovea::Pose2;
using fovea::Pose3;
using fovea::cli::FieldView;

cv::Vec3b at(const cv::Mat& image, const cv::Point& p) {
  const bool inside = cv::Rect(0, 0, image.cols, image.rows).contains(p);
  EXPECT_TRUE(inside) << p;
  return inside ? image.at<cv::Vec3b>(p.y, p.x) : cv::Vec3b();
}

bool isFovRed(const cv::Vec3b& c) { return c[2] > 150 && c[0] < 120 && c[1] < 120; }

TEST(FieldView, MapsMetresToPixelsWithYUp) {
  const FieldView view({-2.0, -1.0}, {2.0, 1.0}, 50.0);
  EXPECT_EQ(view.width(), 200);
  EXPECT_EQ(view.height(), 100);
  EXPECT_EQ(view.pixel({0.0, 0.0}), cv::Point(100, 50));
  // Up in the field is up in the image: the top-left pixel is (-x, +y).
  EXPECT_EQ(view.pixel({-1.99, 0.99}), cv::Point(0, 0));
  EXPECT_EQ(view.pixel({1.99, -0.99}), cv::Point(199, 99));
  EXPECT_TRUE(view.fieldAt(100, 50).isApprox(Eigen::Vector2d(0.01, -0.01)));
}

TEST(OccupancyImage, FreeIsWhiteUnknownMidGreyOccupiedBlack) {
  OccupancyLayer layer;
  layer.reset(GridGeometry({-2.0, -1.0}, 1.0, 4, 2));
  layer.reliabilityTimeout = 0.0;  // no decay: the probabilities are the evidence ratios
  layer.observe(layer.geometry.index(0, 0), 1.0, 0.0f, 1.0f, 0.0f);  // free
  layer.observe(layer.geometry.index(1, 0), 1.0, 1.0f, 0.0f, 0.0f);  // occupied
  layer.observe(layer.geometry.index(2, 1), 1.0, 1.0f, 3.0f, 0.0f);  // p = 0.25
  const FieldView view({-3.0, -1.0}, {2.0, 1.0}, 20.0);  // one metre left of the grid
  const cv::Mat image = fovea::cli::occupancyImage(layer, 1.0, view);
  ASSERT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(at(image, view.pixel({-1.5, -0.5})), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(at(image, view.pixel({-0.5, -0.5})), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(at(image, view.pixel({0.5, 0.5})), cv::Vec3b(191, 191, 191));
  EXPECT_EQ(at(image, view.pixel({1.5, -0.5})), cv::Vec3b(128, 128, 128));  // never observed
  EXPECT_EQ(at(image, view.pixel({-2.5, 0.0})), cv::Vec3b(128, 128, 128));  // outside the grid
}

TEST(OccupancyImage, ExpiredCellsAreUnknown) {
  OccupancyLayer layer;
  layer.reset(GridGeometry({0.0, 0.0}, 0.5, 2, 2));
  layer.reliabilityTimeout = 4.0;
  layer.observe(0, 1.0, 1.0f, 0.0f, 0.0f);
  const FieldView view({0.0, 0.0}, {1.0, 1.0}, 40.0);
  EXPECT_EQ(at(fovea::cli::occupancyImage(layer, 1.0, view), view.pixel({0.25, 0.25})), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(at(fovea::cli::occupancyImage(layer, 3.0, view), view.pixel({0.25, 0.25})), cv::Vec3b(64, 64, 64));
  EXPECT_EQ(at(fovea::cli::occupancyImage(layer, 5.0, view), view.pixel({0.25, 0.25})), cv::Vec3b(128, 128, 128));
}

TEST(OccupancyImage, FusedMapUsesItsProbabilities) {
  ObstacleMap map;
  map.geometry = GridGeometry({0.0, 0.0}, 0.5, 2, 1);
  map.probability = {0.0f, 1.0f};
  map.known = {1, 1};
  const FieldView view({0.0, 0.0}, {1.0, 0.5}, 40.0);
  const cv::Mat image = fovea::cli::occupancyImage(map, view);
  EXPECT_EQ(at(image, view.pixel({0.25, 0.25})), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(at(image, view.pixel({0.75, 0.25})), cv::Vec3b(0, 0, 0));
}

TEST(FieldOfView, IsDrawnWhereTheCameraModelProjectsIt) {
  // A camera 0.5 m above (1, 0.5), looking along +x and pitched down by 0.5 rad.
  const CameraModel camera(640, 480, 1.3962634015954636);
  const Pose3 cameraInRobot(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix(), {0.0, 0.0, 0.5});
  const Pose3 pose = fovea::cli::cameraInField(Pose2(1.0, 0.5, 0.0), cameraInRobot);
  EXPECT_TRUE(pose.translation.isApprox(Eigen::Vector3d(1.0, 0.5, 0.5)));
  const FieldView view({-1.0, -6.0}, {8.0, 7.0}, 50.0);
  cv::Mat image = view.canvas(cv::Scalar(0, 0, 0));
  fovea::cli::drawFieldOfView(image, view, camera, pose, 6.0);

  const std::vector<Eigen::Vector2d> polygon = camera.fieldOfViewPolygon(pose, 6.0);
  ASSERT_GE(polygon.size(), 3u);
  for (const Eigen::Vector2d& corner : polygon) EXPECT_TRUE(isFovRed(at(image, view.pixel(corner)))) << corner.transpose();
  // The optical axis meets the ground 0.5 / tan(0.5) m ahead of the camera: a red dot there.
  const Eigen::Vector2d axis(1.0 + 0.5 / std::tan(0.5), 0.5);
  EXPECT_TRUE(isFovRed(at(image, view.pixel(axis))));
  // Nothing behind the camera or inside the view away from its edge and axis point.
  EXPECT_EQ(at(image, view.pixel({0.0, 0.5})), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(at(image, view.pixel({axis.x() + 0.5, 0.5})), cv::Vec3b(0, 0, 0));
}

TEST(FieldOfView, NothingForACameraLookingUp) {
  const CameraModel camera;
  const Pose3 up(Eigen::AngleAxisd(-1.5, Eigen::Vector3d::UnitY()).toRotationMatrix(), {0.0, 0.0, 0.5});
  const FieldView view({-3.0, -3.0}, {3.0, 3.0}, 20.0);
  cv::Mat image = view.canvas(cv::Scalar(0, 0, 0));
  fovea::cli::drawFieldOfView(image, view, camera, up, 6.0);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0);
}

TEST(FieldView, EllipseAxesFollowTheCovariance) {
  const FieldView view({-1.0, -1.0}, {1.0, 1.0}, 100.0);
  cv::Mat image = view.canvas(cv::Scalar(0, 0, 0));
  // 1-sigma ellipse with semi-axes 0.4 m along (1, 1) / sqrt 2 and 0.1 m across it.
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(M_PI / 4.0).toRotationMatrix();
  const Eigen::Matrix2d covariance = rotation * Eigen::Vector2d(0.16, 0.01).asDiagonal() * rotation.transpose();
  view.drawEllipse(image, Eigen::Vector2d::Zero(), covariance, 1.0, cv::Scalar(255, 255, 255), 3);
  const Eigen::Vector2d along = Eigen::Vector2d(1.0, 1.0).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  EXPECT_GT(at(image, view.pixel(0.4 * along))[0], 0);
  EXPECT_GT(at(image, view.pixel(-0.4 * along))[0], 0);
  EXPECT_GT(at(image, view.pixel(0.1 * across))[0], 0);
  EXPECT_EQ(at(image, view.pixel(0.4 * across))[0], 0);
  EXPECT_EQ(at(image, view.pixel(Eigen::Vector2d::Zero()))[0], 0);
}

TEST(FieldView, NonFiniteCovarianceDrawsNothing) {
  const FieldView view({-1.0, -1.0}, {1.0, 1.0}, 50.0);
  cv::Mat image = view.canvas(cv::Scalar(0, 0, 0));
  view.drawEllipse(image, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Constant(std::nan("")), 2.0, cv::Scalar(255, 255, 255));
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0);
}

TEST(Framed, AddsTitleAndLegendRowsAroundTheView) {
  const cv::Mat view(100, 300, CV_8UC3, cv::Scalar(0, 255, 0));
  const cv::Mat one = fovea::cli::framed(view, "title", {{"a", cv::Scalar(0, 0, 255)}});
  const cv::Mat many = fovea::cli::framed(view, "title", std::vector<fovea::cli::LegendEntry>(12, {"a long legend entry", cv::Scalar(0, 0, 255)}));
  EXPECT_EQ(one.cols, 300);
  EXPECT_GT(one.rows, 100);
  EXPECT_GT(many.rows, one.rows);  // wrapped onto more rows
  // The view itself fills the middle, unchanged.
  EXPECT_EQ(at(one, {150, one.rows / 2}), cv::Vec3b(0, 255, 0));
}

}  // namespace
