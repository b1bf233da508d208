* free format with every section: OBJSENSE, RANGES, bound types, an integer marker
NAME free-all
OBJSENSE
    MAX
ROWS
 N obj
 L lim1
 G lim2
 E myeqn
 N spare
COLUMNS
 x1 obj 1 lim1 1
 x1 lim2 1
 MARKER MARKER INTORG
 x2 obj 2 lim1 1
 x2 myeqn -1
 MARKER MARKER INTEND
 x3 obj -1 myeqn 1
 x4 obj 1.5e-3 lim2 -2.5E+2
RHS
 rhs obj -3 lim1 4
 rhs lim2 1 myeqn 7
RANGES
 rng lim1 2.5 myeqn -3
BOUNDS
 UP bnd x1 4
 MI bnd x2
 BV bnd x3
 FR bnd x4
 LO bnd x4 -Inf
 SC bnd x1 5
ENDATA
