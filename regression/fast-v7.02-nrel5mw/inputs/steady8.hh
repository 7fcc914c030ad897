! Hub-height wind file written for the CurveFAST NREL 5 MW comparison (own data)
! Time  Wind  Wind  Vert.  Horiz.  Vert.  LinV  Gust
! (s)   (m/s) (deg) (m/s)  shear   shear  shear (m/s)
0.0  8.0  0.0  0.0  0.0  0.0  0.0  0.0
9999.9  8.0  0.0  0.0  0.0  0.0  0.0  0.0
