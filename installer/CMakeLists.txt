# Packaging (CPack .deb) grows in the reports-and-exchange issue; for now the CLI installs.
set(CPACK_PACKAGE_NAME apsida)
set(CPACK_PACKAGE_VENDOR "Apsida")
set(CPACK_PACKAGE_CONTACT "apsida@localhost")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
