// A Copy button on every snippet (a file of its own: the page's CSP allows no inline script).
for (const pre of document.querySelectorAll('pre')) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = 'Copy';
  b.addEventListener('click', () => {
    void navigator.clipboard?.writeText(pre.querySelector('code').textContent).then(() => (b.textContent = 'Copied'));
  });
  pre.append(b);
}
