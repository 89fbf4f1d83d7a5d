fovea_add_test(fovea_math_test SOURCES GeometryTest.cpp CameraModelTest.cpp Gaussian2Test.cpp GridPathTest.cpp)
