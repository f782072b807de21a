// The compare widget of phong-demo's HTML reports (`grade --report DIR`, the frame suite's
// report.html), inlined by both; its look is assets/report/report.css.
//
// Each element marked data-compare holds the two frames, the actual one over the expected one.
// The actual frame shows left of the slider's position, the expected one right of it: drag across
// the frames, or use the range input (arrow keys, Home/End). The flicker button alternates the two
// frames whole, where a small shift shows better than across a line. Both controls are native
// <input>/<button>, so they work from the keyboard. Without script the actual frame shows whole
// and the controls stay hidden.
(function () {
  "use strict";
  var FLICKER_MS = 500;

  function setUp(root) {
    var view = root.querySelector(".compare-view");
    var actual = root.querySelector(".compare-actual");
    var handle = root.querySelector(".compare-handle");
    var slider = root.querySelector(".compare-slider");
    var button = root.querySelector(".compare-flicker");
    var showing = root.querySelector(".compare-showing");
    var controls = root.querySelector(".compare-controls");
    if (!view || !actual || !slider || !button) return;
    var timer = null;
    var actualShown = true;

    function clipAt(percent) {
      actual.style.clipPath = "inset(0 " + (100 - percent) + "% 0 0)";
      if (handle) handle.style.left = percent + "%";
      slider.setAttribute("aria-valuetext",
                          "actual left of " + percent + "%, expected right of it");
    }
    function say(text) {
      if (showing) showing.textContent = text;
    }
    function stopFlicker() {
      if (timer === null) return;
      clearInterval(timer);
      timer = null;
      root.classList.remove("flickering");
      button.setAttribute("aria-pressed", "false");
      say("");
      clipAt(Number(slider.value));
    }
    function flip() {
      actualShown = !actualShown;
      actual.style.clipPath = actualShown ? "none" : "inset(0 100% 0 0)";
      say(actualShown ? "showing: actual" : "showing: expected");
    }
    function startFlicker() {
      root.classList.add("flickering");
      button.setAttribute("aria-pressed", "true");
      actualShown = false;
      flip();
      timer = setInterval(flip, FLICKER_MS);
    }
    function fromPointer(event) {
      var box = view.getBoundingClientRect();
      var percent = Math.round(100 * (event.clientX - box.left) / Math.max(box.width, 1));
      slider.value = String(Math.min(100, Math.max(0, percent)));
      stopFlicker();
      clipAt(Number(slider.value));
    }

    slider.addEventListener("input", function () {
      stopFlicker();
      clipAt(Number(slider.value));
    });
    button.addEventListener("click", function () {
      if (timer === null) startFlicker(); else stopFlicker();
    });
    // A drag across the frames moves the line: the browser's own image drag (which would take
    // the pointer away, and the line with it) is refused.
    var images = view.querySelectorAll("img");
    for (var i = 0; i < images.length; ++i) images[i].draggable = false;
    view.addEventListener("dragstart", function (event) { event.preventDefault(); });
    view.addEventListener("pointerdown", function (event) {
      if (event.button !== 0) return;
      event.preventDefault();
      view.setPointerCapture(event.pointerId);
      fromPointer(event);
    });
    view.addEventListener("pointermove", function (event) {
      if (view.hasPointerCapture(event.pointerId)) fromPointer(event);
    });
    if (controls) controls.hidden = false;
    if (handle) handle.hidden = false;
    clipAt(Number(slider.value));
  }

  function setUpAll() {
    var widgets = document.querySelectorAll("[data-compare]");
    for (var i = 0; i < widgets.length; ++i) setUp(widgets[i]);
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", setUpAll);
  } else {
    setUpAll();
  }
})();
