gf_add_executable(demChuteFoam DEPS gf_dem)
