# Tests of firmware/, one folder per part of it (so far the CAN message set).
add_subdirectory(can)
