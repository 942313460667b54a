# cmake -DTOOL=<path or NOTFOUND> -DMESSAGE=<text> -P require_tool.cmake
# Stands in for a test whose tool is missing: fails with the message instead of skipping silently.
cmake_minimum_required(VERSION 3.25)
if(NOT TOOL OR NOT EXISTS "${TOOL}")
  message(FATAL_ERROR "${MESSAGE}")
endif()
