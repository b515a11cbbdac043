stabgeom_add_test(proofs_test
  SOURCES catalogue_test.cpp
  LIBS stabgeom_catalogue stabgeom_proofs)
