fovea_add_test(fovea_sim_test
  SOURCES DescriptionFilesTest.cpp ErrorSourcesTest.cpp RendererTest.cpp RepresentationsTest.cpp WorldTest.cpp
  LIBS fovea_sim)
