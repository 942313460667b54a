# CPSDRIVE_SANITIZE=ON builds every target with AddressSanitizer and UndefinedBehaviorSanitizer.
# UBSan is made fatal so that a test that triggers undefined behaviour fails instead of printing.
if(CPSDRIVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
