# curvetrack-launch (deploy/launch/curvetrack-launch, Python 3 + python3-yaml): linked into build/bin
# so it runs as build/bin/curvetrack-launch next to the services it starts, and installed to bin/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy/launch/curvetrack-launch ${CMAKE_BINARY_DIR}/bin/curvetrack-launch SYMBOLIC)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/launch/curvetrack-launch DESTINATION ${CMAKE_INSTALL_BINDIR})
