fovea_add_test(fovea_sim_test
  SOURCES DescriptionFilesTest.cpp ErrorSourcesTest.cpp LitRendererTest.cpp RendererTest.cpp RepresentationsTest.cpp WorldTest.cpp
  LIBS fovea_sim)
