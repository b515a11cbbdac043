stabgeom_add_test(aero_test
  SOURCES atmosphere_test.cpp fit_test.cpp roll_channel_test.cpp gyro_test.cpp
  LIBS stabgeom_aero)
