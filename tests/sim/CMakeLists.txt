fovea_add_test(fovea_sim_test
  SOURCES DescriptionFilesTest.cpp RendererTest.cpp WorldTest.cpp
  LIBS fovea_sim)
