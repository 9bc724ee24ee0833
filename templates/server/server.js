// The live preview: as a student pauses typing, the part's answer is saved and shown as it is read.
// The page works without this script (Save shows the same preview); it only makes it immediate.
"use strict";
(function () {
  const form = document.querySelector("form.answers[data-preview]");
  const token = document.querySelector('meta[name="csrf-token"]');
  if (!form || !token) return;
  const saved = form.querySelector(".saved");
  const timers = new Map();
  const PAUSE_MS = 300;

  async function preview(input) {
    const box = document.getElementById(input.getAttribute("aria-describedby").split(" ")[1]);
    let reply;
    try {
      reply = await fetch(form.dataset.preview, {
        method: "POST", credentials: "same-origin",
        headers: { "content-type": "application/json", "x-csrf-token": token.content },
        body: JSON.stringify({ part: input.dataset.part, text: input.value }),
      });
    } catch (error) {
      if (saved) saved.textContent = "Not saved: the server cannot be reached. Press Save when it is back.";
      return;
    }
    const data = await reply.json().catch(() => ({}));
    if (!reply.ok) {
      if (saved) saved.textContent = data.error || "Not saved; press Save.";
      return;
    }
    // The server's HTML is its own escaped rendering of the answer (MathML, or the format advice).
    box.innerHTML = '<span class="preview-label">Read as:</span> ' + data.html;
    if (saved) saved.textContent = "Saved.";
  }

  form.querySelectorAll("[data-part]").forEach((input) => {
    input.addEventListener("input", () => {
      clearTimeout(timers.get(input));
      if (saved) saved.textContent = "";
      timers.set(input, setTimeout(() => preview(input), PAUSE_MS));
    });
  });
})();
