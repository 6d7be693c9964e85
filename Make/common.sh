# Shared by the Make/ scripts: where things are, and a quiet, idempotent package install.
TESSERA_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TESSERA_BUILD="${TESSERA_BUILD:-$TESSERA_ROOT/Build/Release}"
TESSERA_JOBS="${TESSERA_JOBS:-$(nproc)}"

# apt_install PKG...: installs the packages that are missing; runs `apt-get update`
# once, and only when something is missing, so a re-run costs a dpkg query.
apt_install() {
  local missing=()
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
