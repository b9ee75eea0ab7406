gf_add_executable(pivFoam DEPS gf_piv)
