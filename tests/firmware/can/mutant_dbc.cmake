# cmake -DIN=<dbc> -DOUT=<dbc> -P mutant_dbc.cmake
# The DBC change of test_dbc_mutation.cpp: SENSOR_GAP gets a new signal ahead_length (bits 28..35,
# 0.1 m steps, 0..25 m) and its rel_speed moves from bits 28..41 to bits 50..63. Nothing else in the
# project is edited: the generator and the same firmware sources must turn this into a working codec.
file(READ ${IN} text)
set(from " SG_ rel_speed : 28|14@1- (0.01,0) [-50|50] \"m/s\" ECU\n")
set(to " SG_ ahead_length : 28|8@1+ (0.1,0) [0|25] \"m\" ECU\n SG_ rel_speed : 50|14@1- (0.01,0) [-50|50] \"m/s\" ECU\n")
string(REPLACE "${from}" "${to}" mutated "${text}")
if(mutated STREQUAL text)
  message(FATAL_ERROR "the SENSOR_GAP.rel_speed line is not in ${IN}: update mutant_dbc.cmake")
endif()
file(WRITE ${OUT} "${mutated}")
