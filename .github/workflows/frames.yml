# The shader gate: the README's test command in a bare Debian container, then the frame suite's
# JUnit and report kept, whatever the outcome (docs/regression-testing.md, "In CI").
# Each job is one Debian release; a team that keeps a reference set per CI machine adds its
# runner (a GPU) as a job of its own, and its set is picked by GL_RENDERER.
name: frames
on: [push, pull_request]
jobs:
  test:
    strategy:
      fail-fast: false
      matrix:
        debian: [bookworm, trixie]
    runs-on: ubuntu-latest
    container: debian:${{ matrix.debian }}
    steps:
      - name: git and sudo, which the bare image lacks (install-deps.sh uses sudo when not root)
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates sudo
      - uses: actions/checkout@v4
      - name: install, build and test (the README's test command)
        run: scripts/test.sh
      - name: the frame suite again, with JUnit, on each driver Mesa offers
        if: always()
        run: |
          for driver in llvmpipe softpipe; do
            GALLIUM_DRIVER=$driver python3 tests/frames/frames.py run --build-dir build \
              --work-dir build/frames-$driver --junit build/frames-$driver/junit.xml || status=1
          done
          exit ${status:-0}
      - name: keep the reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: frames-${{ matrix.debian }}
          path: |
            build/frames-*/junit.xml
            build/frames-*/report.html
            build/frames-*/failures/
            build/tests/frames/report.html
