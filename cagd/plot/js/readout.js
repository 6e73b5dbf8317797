// The line of text above a figure shows its source's text column (escaped: it is data).
// args: div, source
const text = String(source.data.text[0]);
div.text = text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
