# The command-line conventions every script keeps (README, "Conventions"):
# --help prints the script's usage, its header comment, on standard output;
# --version prints its name and the project's version (CMakeLists.txt's
# project()); both exit 0 before the script does anything else. A script
# whose first argument is a build folder refuses one that looks like an
# option, so that a mistyped option never runs with it as the folder.
#   source "$(dirname "$0")/lib/cli.sh"; cli_standard_options "$0" "$@"

cli_version() {
  sed -n 's/^project(icpgolog VERSION \([0-9.]*\).*/\1/p' \
      "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/CMakeLists.txt"
}

# The comment block after the shebang, without its leading '# '.
cli_usage() {
  sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$1"
}

cli_standard_options() {
  local script=$1 a
  shift
  for a in "$@"; do
    case $a in
      --) return 0 ;;
      -h|--help) cli_usage "$script"; exit 0 ;;
      --version) printf '%s %s\n' "$(basename "$script")" "$(cli_version)"; exit 0 ;;
    esac
  done
}

# For scripts taking `[BUILD_DIR]`: anything starting with '-' is a bad option.
cli_build_dir_arg() {
  local script=$1
  shift
  if [ $# -gt 0 ] && [[ $1 == -* ]]; then
    echo "$(basename "$script"): unknown option '$1' (see --help)" >&2
    exit 2
  fi
}
