# GitLab CI: check a protocol's timings against a committed baseline file in every
# pipeline; GitLab shows the JUnit report in the merge request and in the pipeline's
# Tests tab (docs/check.md).
# Copy to .gitlab-ci.yml of the repository that holds your scenarios and baseline files,
# with swarmsim in it as a git submodule at swarmsim/ (`git submodule add <swarmsim
# repository> swarmsim`): the submodule pins the version the baseline was recorded with.
swarmsim-check:
  image: debian:12                # swarmsim's scripts/setup-deps.sh installs Debian 12 packages
  variables:
    GIT_SUBMODULE_STRATEGY: recursive
  before_script:
    # Install and build swarmsim (as its README does).
    - swarmsim/scripts/setup-deps.sh
    - make -C swarmsim build
    - export PATH="$PWD/swarmsim/build/bin:$PATH"
  script:
    - swarmsim check scenarios/takeoff.yaml --baseline baselines/takeoff.json --junit swarmsim-check.xml
  artifacts:
    when: always
    reports:
      junit: swarmsim-check.xml
    paths:
      - runs/check/
    expire_in: 1 week
