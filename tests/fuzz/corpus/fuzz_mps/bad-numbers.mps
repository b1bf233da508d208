NAME bad
ROWS
 N obj
 L r
COLUMNS
 x obj 0x10 r 1
RHS
 rhs r nan
ENDATA
