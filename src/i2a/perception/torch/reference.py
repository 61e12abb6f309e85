#!/usr/bin/python3
"""Reference data for the sam and clip backends' tests, made in the system python3 with torch.

Writes into OUT_DIR:
- tiny random models with CLIP's interface (clip.pt: methods encode_image and encode_text,
  attributes input_resolution, context_length, vocab_size; its image path casts to half as
  OpenAI's archives do; clip_open.pt, the same model through scripts/export_open_clip.py) and
  with SAM's, through scripts/export_sam.py (sam_encoder.pt, sam_decoder.pt, and
  sam_decoder_loop.pt, its one-prompt-at-a-time form), plus files that are not what they should
  be;
- a byte-pair vocabulary learnt from a generated text (vocab.txt and vocab.txt.gz) and the ids
  CLIP's tokenizer gives for texts with unicode, punctuation, entities and more tokens than fit;
- crops, their embeddings and the paper's scores for text and image queries;
- a SAM input image, its preprocessed tensor, point-prompt logits and the automatic mask
  generator's masks; fixed logits and the masks SAM's mask selection keeps from them.
Everything is a transcription of openai/CLIP's and segment_anything's Python code, made
independent of the C++ side (Pillow resizes, re with Unicode classes built from unicodedata).

Usage: reference.py OUT_DIR
"""
import gzip
import html
import json
import os
import re
import sys
import unicodedata
from collections import deque

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image

# the export scripts users run on real checkpoints; the tiny models go through them too (no
# bytecode left in the source tree)
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..",
                                "scripts"))
import export_open_clip  # noqa: E402
import export_sam  # noqa: E402

torch.manual_seed(0)
RNG = np.random.default_rng(0)
OUT = sys.argv[1]
os.makedirs(OUT, exist_ok=True)


def save_f32(name, array):
    np.ascontiguousarray(array, dtype=np.float32).tofile(os.path.join(OUT, name))


def save_u8(name, array):
    np.ascontiguousarray(array, dtype=np.uint8).tofile(os.path.join(OUT, name))


# ---------------------------------------------------------------- CLIP's tokenizer

def bytes_to_unicode():
    bs = list(range(ord("!"), ord("~") + 1)) + list(range(ord("¡"), ord("¬") + 1)) + \
        list(range(ord("®"), ord("ÿ") + 1))
    cs = bs[:]
    n = 0
    for b in range(2 ** 8):
        if b not in bs:
            bs.append(b)
            cs.append(2 ** 8 + n)
            n += 1
    return dict(zip(bs, [chr(n) for n in cs]))


def unicode_class(prefix):
    """A re character-class body of every code point whose category starts with prefix."""
    ranges = []
    for c in range(0x110000):
        if unicodedata.category(chr(c)).startswith(prefix):
            if ranges and ranges[-1][1] == c - 1:
                ranges[-1][1] = c
            else:
                ranges.append([c, c])
    return "".join(re.escape(chr(a)) + ("-" + re.escape(chr(b)) if b > a else "")
                   for a, b in ranges)


LETTERS, NUMBERS = unicode_class("L"), unicode_class("N")
# CLIP's pattern with \p{L} and \p{N} spelt out for the standard library's re
PATTERN = re.compile(
    r"<\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[" + LETTERS + r"]+|[" +
    NUMBERS + r"]|[^\s" + LETTERS + NUMBERS + r"]+", re.IGNORECASE)


def clean(text):
    text = html.unescape(html.unescape(text)).strip()
    return re.sub(r"\s+", " ", text).strip().lower()


def get_pairs(word):
    return set(zip(word[:-1], word[1:]))


class SimpleTokenizer:
    """openai/CLIP's simple_tokenizer.SimpleTokenizer, without ftfy."""

    def __init__(self, bpe_path):
        self.byte_encoder = bytes_to_unicode()
        merges = gzip.open(bpe_path).read().decode("utf-8").split("\n")
        merges = merges[1:49152 - 256 - 2 + 1]
        merges = [tuple(merge.split()) for merge in merges if merge]
        vocab = list(bytes_to_unicode().values())
        vocab = vocab + [v + "</w>" for v in vocab]
        for merge in merges:
            vocab.append("".join(merge))
        vocab.extend(["<|startoftext|>", "<|endoftext|>"])
        self.vocab_size = len(vocab)
        self.encoder = dict(zip(vocab, range(len(vocab))))
        self.bpe_ranks = dict(zip(merges, range(len(merges))))
        self.cache = {"<|startoftext|>": "<|startoftext|>", "<|endoftext|>": "<|endoftext|>"}

    def bpe(self, token):
        if token in self.cache:
            return self.cache[token]
        word = tuple(token[:-1]) + (token[-1] + "</w>",)
        pairs = get_pairs(word)
        if not pairs:
            return token + "</w>"
        while True:
            bigram = min(pairs, key=lambda pair: self.bpe_ranks.get(pair, float("inf")))
            if bigram not in self.bpe_ranks:
                break
            first, second = bigram
            new_word = []
            i = 0
            while i < len(word):
                try:
                    j = word.index(first, i)
                    new_word.extend(word[i:j])
                    i = j
                except ValueError:
                    new_word.extend(word[i:])
                    break
                if word[i] == first and i < len(word) - 1 and word[i + 1] == second:
                    new_word.append(first + second)
                    i += 2
                else:
                    new_word.append(word[i])
                    i += 1
            word = tuple(new_word)
            if len(word) == 1:
                break
            pairs = get_pairs(word)
        word = " ".join(word)
        self.cache[token] = word
        return word

    def encode(self, text):
        ids = []
        for token in re.findall(PATTERN, clean(text)):
            token = "".join(self.byte_encoder[b] for b in token.encode("utf-8"))
            ids.extend(self.encoder[t] for t in self.bpe(token).split(" "))
        return ids

    def tokenize(self, text, context_length):
        """clip.tokenize(text, context_length, truncate=True) for one text."""
        tokens = [self.encoder["<|startoftext|>"]] + self.encode(text) + \
            [self.encoder["<|endoftext|>"]]
        if len(tokens) > context_length:
            tokens = tokens[:context_length]
            tokens[-1] = self.encoder["<|endoftext|>"]
        return tokens + [0] * (context_length - len(tokens))


TEXTS = [
    "the red heart",
    "The Red and Blue Stripe HEART!!!",
    "a  bowl\t\twith\nnew-lines, commas; and... dots?",
    "it's what they'll say: we've 2 o'clock, I'd 'Re'",
    "café naïve Ünïcödé ΣΊΣΥΦΟΣ İstanbul straße",
    "日本語のテキスト and 中文 mixed",
    "emoji 🙂🚀 and symbols ©®™ ½ ² ٣",
    "entities &amp; &lt;tags&gt; &#39;quoted&#39; &amp;amp; &#x263A;",
    "\u00a0non\u00a0breaking\u3000ideographic space ",
    "<|startoftext|> markers <|endoftext|> inside",
    " ".join("word%d" % i for i in range(60)) + " the end",
]


def learn_merges(texts, count):
    """A small byte-pair vocabulary: the most frequent pairs of the texts' pieces, merged."""
    enc = bytes_to_unicode()
    words = {}
    for t in texts:
        for piece in re.findall(PATTERN, clean(t)):
            w = tuple("".join(enc[b] for b in piece.encode("utf-8")))
            w = w[:-1] + (w[-1] + "</w>",)
            words[w] = words.get(w, 0) + 1
    merges = []
    for _ in range(count):
        pairs = {}
        for w, n in words.items():
            for p in zip(w[:-1], w[1:]):
                pairs[p] = pairs.get(p, 0) + n
        if not pairs:
            break
        best = max(sorted(pairs), key=lambda p: pairs[p])
        merges.append(best)
        merged = {}
        for w, n in words.items():
            out, i = [], 0
            while i < len(w):
                if i + 1 < len(w) and (w[i], w[i + 1]) == best:
                    out.append(w[i] + w[i + 1])
                    i += 2
                else:
                    out.append(w[i])
                    i += 1
            merged[tuple(out)] = n
        words = merged
    return merges


def write_tokenizer():
    merges = learn_merges(TEXTS, 300)
    text = "#version: generated\n" + "\n".join(a + " " + b for a, b in merges)
    with open(os.path.join(OUT, "vocab.txt"), "w", encoding="utf-8") as f:
        f.write(text)
    with gzip.open(os.path.join(OUT, "vocab.txt.gz"), "wb") as f:
        f.write(text.encode("utf-8"))
    tok = SimpleTokenizer(os.path.join(OUT, "vocab.txt.gz"))
    cases = [{"text": t, "ids": tok.tokenize(t, 77)} for t in TEXTS]
    return tok, cases


# ---------------------------------------------------------------- a tiny CLIP

CLIP_MEAN = np.array([0.48145466, 0.4578275, 0.40821073], dtype=np.float32)
CLIP_STD = np.array([0.26862954, 0.26130258, 0.27577711], dtype=np.float32)


class TinyClip(torch.nn.Module):
    """CLIP's interface, in single precision."""

    def __init__(self, vocab_size):
        super().__init__()
        self.register_buffer("input_resolution", torch.tensor(32))
        self.context_length = 77
        self.vocab_size = vocab_size
        self.conv = torch.nn.Conv2d(3, 8, 8, stride=8)
        self.visual_proj = torch.nn.Linear(8 * 16, 16)
        self.token_embedding = torch.nn.Embedding(vocab_size, 16)
        self.positional = torch.nn.Parameter(torch.randn(77, 16) * 0.1)
        self.text_proj = torch.nn.Linear(16, 16)

    def cast(self, image: torch.Tensor) -> torch.Tensor:
        return image.float()

    def image_features(self, image: torch.Tensor) -> torch.Tensor:
        x = self.cast(image)
        x = torch.relu(self.conv(x)).flatten(1)
        return self.visual_proj(x)

    def text_features(self, text: torch.Tensor) -> torch.Tensor:
        x = self.token_embedding(text) + self.positional
        x = torch.cumsum(x, dim=1) / 4.0
        x = x[torch.arange(x.shape[0]), text.argmax(dim=-1)]
        return self.text_proj(x)

    # plain methods, as open_clip's models have them
    def encode_image(self, image):
        return self.image_features(image)

    def encode_text(self, text):
        return self.text_features(text)


class HalfCastClip(TinyClip):
    """The same, scripted, with the image cast to half first as in OpenAI's archives (made on a
    GPU in half precision): a CPU runs it only once the cast is made a cast to float."""

    def cast(self, image: torch.Tensor) -> torch.Tensor:
        return image.to(torch.float16)

    @torch.jit.export
    def encode_image(self, image: torch.Tensor) -> torch.Tensor:
        return self.image_features(image)

    @torch.jit.export
    def encode_text(self, text: torch.Tensor) -> torch.Tensor:
        return self.text_features(text)

    def forward(self, image: torch.Tensor, text: torch.Tensor) -> torch.Tensor:
        return self.encode_image(image) @ self.encode_text(text).t()


class ScriptedClip(HalfCastClip):
    """Scripted, in single precision."""

    def cast(self, image: torch.Tensor) -> torch.Tensor:
        return image.float()


def clip_preprocess(img, r):
    """torchvision's Resize(r, BICUBIC), CenterCrop(r), ToTensor, Normalize, as CLIP uses them."""
    w, h = img.size
    short, long = (w, h) if w <= h else (h, w)
    if short != r:
        new_short, new_long = r, int(r * long / short)
        size = (new_short, new_long) if w <= h else (new_long, new_short)
        img = img.resize(size, Image.BICUBIC)
    w, h = img.size
    top, left = int(round((h - r) / 2.0)), int(round((w - r) / 2.0))
    img = img.crop((left, top, left + r, top + r))
    x = torch.from_numpy(np.asarray(img, dtype=np.uint8).copy()).permute(2, 0, 1).float() / 255
    return (x - torch.from_numpy(CLIP_MEAN)[:, None, None]) / torch.from_numpy(CLIP_STD)[:, None, None]


def random_crop_image(h, w):
    """An object on black, as ImageCrop cuts it: a coloured blob with noise."""
    yy, xx = np.mgrid[0:h, 0:w]
    inside = ((yy - h / 2) / (h / 2)) ** 2 + ((xx - w / 2) / (w / 2)) ** 2 < 1
    colour = RNG.integers(40, 256, size=3)
    img = np.clip(colour + RNG.integers(-30, 30, size=(h, w, 3)), 0, 255)
    return (img * inside[..., None]).astype(np.uint8)


def scores(model, images, query_features):
    feats = model.encode_image(torch.stack([clip_preprocess(i, 32) for i in images]))
    feats = feats / feats.norm(dim=-1, keepdim=True)
    q = query_features / query_features.norm(dim=-1, keepdim=True)
    return (100.0 * feats @ q.t()).softmax(dim=0)[:, 0]


def floor(s):
    return torch.where(s < 0.1, torch.zeros_like(s), s)


def write_clip(tok):
    reference = TinyClip(tok.vocab_size).eval()
    archive = HalfCastClip(tok.vocab_size)
    archive.load_state_dict(reference.state_dict())
    torch.jit.script(archive.eval()).save(os.path.join(OUT, "clip.pt"))
    export_open_clip.export(TinyClip(tok.vocab_size), 32, 77, tok.vocab_size,
                            os.path.join(OUT, "clip_open.pt"))
    opened = torch.jit.load(os.path.join(OUT, "clip_open.pt"))
    wrong_vocab = ScriptedClip(tok.vocab_size + 5)
    torch.jit.script(wrong_vocab.eval()).save(os.path.join(OUT, "clip_wrong_vocab.pt"))
    sizes = [(20, 30), (32, 32), (50, 41), (7, 90), (33, 33), (64, 20)]
    crops = []
    for i, (h, w) in enumerate(sizes):
        arr = random_crop_image(h, w)
        Image.fromarray(arr).save(os.path.join(OUT, "crop%d.png" % i))
        crops.append(Image.fromarray(arr))
    with torch.no_grad():
        emb = reference.encode_image(torch.stack([clip_preprocess(c, 32) for c in crops]))
        pre = clip_preprocess(crops[0], 32)
        queries = ["the red heart", "a blue bowl", TEXTS[4]]
        text = []
        for q in queries:
            ids = torch.tensor([tok.tokenize(q, 77)])
            text.append({"text": q, "scores": floor(scores(reference, crops, reference.encode_text(ids))).tolist()})
        query = crops[2]
        up = scores(reference, crops, reference.encode_image(clip_preprocess(query, 32)[None]))
        turned = query.rotate(90, expand=True)
        rot = scores(reference, crops, reference.encode_image(clip_preprocess(turned, 32)[None]))
        image_scores = floor((up + rot) / 2).tolist()
        open_emb = opened.encode_image(torch.stack([clip_preprocess(c, 32) for c in crops]))
    save_f32("crop0_preprocessed.bin", pre.numpy())
    return {"crops": len(crops), "embeddings": emb.tolist(), "open_embeddings": open_emb.tolist(), "text_queries": text,
            "image_query": 2, "image_scores": image_scores, "vocab_size": tok.vocab_size}


# ---------------------------------------------------------------- a tiny SAM

SAM_SIZE = 64


class TinyImageEncoder(torch.nn.Module):
    img_size = SAM_SIZE

    def __init__(self):
        super().__init__()
        self.conv = torch.nn.Conv2d(3, 8, 4, stride=4)

    def forward(self, x):
        return torch.tanh(self.conv(x))


class TinyPromptEncoder(torch.nn.Module):
    """PromptEncoder's interface: the points as the sparse embedding, no dense one."""

    def forward(self, points, boxes, masks):
        coords, labels = points
        return torch.cat([coords + 0.5, labels[..., None]], dim=-1), torch.zeros(1, 1, 1, 1)

    def get_dense_pe(self):
        return torch.zeros(1, 1, 1, 1)


class TinyMaskDecoder(torch.nn.Module):
    """MaskDecoder's interface: 3 masks per prompt at a quarter of the input size, each a bump of
    its own radius around the point plus image features, and a predicted IoU."""

    def __init__(self):
        super().__init__()
        self.features = torch.nn.Conv2d(8, 3, 1)
        self.iou_head = torch.nn.Linear(3, 3)
        self.register_buffer("radii", torch.tensor([5.0, 9.0, 15.0]))

    def forward(self, image_embeddings, image_pe, sparse_prompt_embeddings,
                dense_prompt_embeddings, multimask_output):
        low = SAM_SIZE // 4
        f = F.interpolate(self.features(image_embeddings), size=(low, low), mode="bilinear",
                          align_corners=False)  # [1, 3, low, low]
        centres = (torch.arange(low, dtype=torch.float32) + 0.5) * 4
        p = sparse_prompt_embeddings[:, 0, :]  # [B, 3]: x, y, label
        dy = centres[None, :, None] - p[:, 1, None, None]
        dx = centres[None, None, :] - p[:, 0, None, None]
        d2 = (dx * dx + dy * dy)[:, None, :, :]  # [B, 1, low, low]
        bump = 60.0 * (1 - d2 / (self.radii[None, :, None, None] ** 2))
        masks = bump * p[:, 2, None, None, None] + 2.0 * f + image_pe + dense_prompt_embeddings
        pooled = torch.tanh(masks).mean(dim=(2, 3))  # [B, 3]
        iou = 0.8 + 0.2 * torch.sigmoid(self.iou_head(pooled) * 4)
        return masks, iou


class TinySam(torch.nn.Module):
    """segment_anything's Sam as the export script reads it."""
    mask_threshold = 0.0

    def __init__(self):
        super().__init__()
        self.image_encoder = TinyImageEncoder()
        self.prompt_encoder = TinyPromptEncoder()
        self.mask_decoder = TinyMaskDecoder()
        self.register_buffer("pixel_mean", torch.tensor([123.675, 116.28, 103.53]).view(-1, 1, 1))
        self.register_buffer("pixel_std", torch.tensor([58.395, 57.12, 57.375]).view(-1, 1, 1))


def sam_preprocess(arr):
    """ResizeLongestSide(image_size).apply_image then Sam.preprocess."""
    h, w = arr.shape[:2]
    scale = SAM_SIZE * 1.0 / max(h, w)
    newh, neww = int(h * scale + 0.5), int(w * scale + 0.5)
    resized = np.array(Image.fromarray(arr).resize((neww, newh), Image.BILINEAR))
    x = torch.as_tensor(resized).permute(2, 0, 1).contiguous()[None]
    mean = torch.tensor([123.675, 116.28, 103.53]).view(-1, 1, 1)
    std = torch.tensor([58.395, 57.12, 57.375]).view(-1, 1, 1)
    x = (x - mean) / std
    x = F.pad(x, (0, SAM_SIZE - neww, 0, SAM_SIZE - newh))
    return x, (newh, neww)


def postprocess_masks(masks, input_size, original_size):
    masks = F.interpolate(masks, (SAM_SIZE, SAM_SIZE), mode="bilinear", align_corners=False)
    masks = masks[..., : input_size[0], : input_size[1]]
    return F.interpolate(masks, original_size, mode="bilinear", align_corners=False)


def predict(sam, x, input_size, original_size, points_xy):
    """SamPredictor.predict_torch with one positive point per prompt, multimask, logits."""
    h, w = original_size
    coords = np.array(points_xy, dtype=float)
    coords[:, 0] *= input_size[1] / w
    coords[:, 1] *= input_size[0] / h
    emb = sam.image_encoder(x)
    low, iou = export_sam.PointDecoder(sam)(
        emb, torch.as_tensor(coords, dtype=torch.float32)[:, None, :],
        torch.ones(len(points_xy), 1))
    return postprocess_masks(low, input_size, original_size), iou


# segment_anything's automatic mask generator, one crop (the whole image)

def stability_score(masks, threshold, offset):
    inter = (masks > (threshold + offset)).sum(-1, dtype=torch.int16).sum(-1, dtype=torch.int32)
    union = (masks > (threshold - offset)).sum(-1, dtype=torch.int16).sum(-1, dtype=torch.int32)
    return inter / union


def mask_to_box(masks):
    """batched_mask_to_box: x0, y0, x1, y1 inclusive, zeros for an empty mask."""
    if masks.numel() == 0:
        return torch.zeros(0, 4, dtype=torch.int)
    h, w = masks.shape[-2:]
    in_height, _ = torch.max(masks, dim=-1)
    in_height_coords = in_height * torch.arange(h)[None, :]
    bottom_edges, _ = torch.max(in_height_coords, dim=-1)
    in_height_coords = in_height_coords + h * (~in_height)
    top_edges, _ = torch.min(in_height_coords, dim=-1)
    in_width, _ = torch.max(masks, dim=-2)
    in_width_coords = in_width * torch.arange(w)[None, :]
    right_edges, _ = torch.max(in_width_coords, dim=-1)
    in_width_coords = in_width_coords + w * (~in_width)
    left_edges, _ = torch.min(in_width_coords, dim=-1)
    empty = (right_edges < left_edges) | (bottom_edges < top_edges)
    out = torch.stack([left_edges, top_edges, right_edges, bottom_edges], dim=-1)
    return out * (~empty).unsqueeze(-1)


def nms(boxes, scores, threshold):
    """torchvision.ops.nms, ties in score kept in input order."""
    order = torch.argsort(scores, descending=True, stable=True).tolist()
    boxes = boxes.float()
    area = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    keep, suppressed = [], set()
    for i in order:
        if i in suppressed:
            continue
        keep.append(i)
        for j in order:
            if j == i or j in suppressed:
                continue
            xx1, yy1 = torch.max(boxes[i, 0], boxes[j, 0]), torch.max(boxes[i, 1], boxes[j, 1])
            xx2, yy2 = torch.min(boxes[i, 2], boxes[j, 2]), torch.min(boxes[i, 3], boxes[j, 3])
            inter = torch.clamp(xx2 - xx1, min=0) * torch.clamp(yy2 - yy1, min=0)
            if inter / (area[i] + area[j] - inter) > threshold:
                suppressed.add(j)
    return keep


def components(mask):
    """8-connected labels in raster order of first pixel, and each label's size."""
    h, w = mask.shape
    labels = np.zeros((h, w), dtype=np.int32)
    sizes = [0]
    for r in range(h):
        for c in range(w):
            if mask[r, c] and not labels[r, c]:
                n = len(sizes)
                labels[r, c] = n
                size, queue = 0, deque([(r, c)])
                while queue:
                    y, x = queue.popleft()
                    size += 1
                    for dy in (-1, 0, 1):
                        for dx in (-1, 0, 1):
                            yy, xx = y + dy, x + dx
                            if 0 <= yy < h and 0 <= xx < w and mask[yy, xx] and not labels[yy, xx]:
                                labels[yy, xx] = n
                                queue.append((yy, xx))
                sizes.append(size)
    sizes[0] = int((labels == 0).sum())
    return labels, sizes


def remove_small_regions(mask, area_thresh, mode):
    correct_holes = mode == "holes"
    working_mask = (correct_holes ^ mask).astype(np.uint8)
    regions, all_sizes = components(working_mask)
    n_labels = len(all_sizes)
    sizes = all_sizes[1:]
    small_regions = [i + 1 for i, s in enumerate(sizes) if s < area_thresh]
    if len(small_regions) == 0:
        return mask, False
    fill_labels = [0] + small_regions
    if not correct_holes:
        fill_labels = [i for i in range(n_labels) if i not in fill_labels]
        if len(fill_labels) == 0:
            fill_labels = [int(np.argmax(sizes)) + 1]
    return np.isin(regions, fill_labels), True


def select(logits, iou, params, mask_threshold=0.0):
    """_process_batch's filters for every batch at once, _process_crop's NMS, then
    postprocess_small_regions: the kept masks, in order."""
    keep = iou > params["pred_iou_thresh"]
    logits, iou = logits[keep], iou[keep]
    stab = stability_score(logits, mask_threshold, params["stability_score_offset"])
    keep = stab >= params["stability_score_thresh"]
    masks, iou = logits[keep] > mask_threshold, iou[keep]
    boxes = mask_to_box(masks)
    order = nms(boxes, iou, params["box_nms_thresh"])
    masks = [masks[i].numpy() for i in order]
    if params["min_mask_region_area"] <= 0:
        return masks
    new_masks, unchanged = [], []
    for m in masks:
        m, changed = remove_small_regions(m, params["min_mask_region_area"], "holes")
        same = not changed
        m, changed = remove_small_regions(m, params["min_mask_region_area"], "islands")
        new_masks.append(m)
        unchanged.append(float(same and not changed))
    if not new_masks:
        return []
    boxes = mask_to_box(torch.as_tensor(np.stack(new_masks)))
    order = nms(boxes, torch.tensor(unchanged), params["box_nms_thresh"])
    return [new_masks[i] for i in order]


def point_grid(n):
    offset = 1 / (2 * n)
    side = np.linspace(offset, 1 - offset, n)
    xs = np.tile(side[None, :], (n, 1))
    ys = np.tile(side[:, None], (1, n))
    return np.stack([xs, ys], axis=-1).reshape(-1, 2)


def sam_image():
    """A table with a few coloured objects, 30 x 50."""
    img = np.full((30, 50, 3), 50, dtype=np.uint8)
    for (r, c, h, w) in [(4, 5, 9, 11), (15, 22, 10, 8), (6, 34, 12, 12)]:
        img[r:r + h, c:c + w] = RNG.integers(60, 256, size=3)
    return img


def write_sam():
    sam = TinySam().eval()
    how = export_sam.export(sam, os.path.join(OUT, "sam_encoder.pt"),
                            os.path.join(OUT, "sam_decoder.pt"))
    assert how == "batched", how
    with torch.no_grad():
        emb = sam.image_encoder(torch.zeros(1, 3, SAM_SIZE, SAM_SIZE))
        single = torch.jit.trace(export_sam.PointDecoder(sam),
                                 (emb, torch.zeros(1, 1, 2), torch.ones(1, 1)))
        torch.jit.script(export_sam.LoopDecoder(single)).save(
            os.path.join(OUT, "sam_decoder_loop.pt"))
        torch.jit.trace(sam.image_encoder, torch.zeros(1, 3, SAM_SIZE, SAM_SIZE)).save(
            os.path.join(OUT, "sam_encoder_bare.pt"))

        img = sam_image()
        Image.fromarray(img).save(os.path.join(OUT, "sam_image.png"))
        x, input_size = sam_preprocess(img)
        save_f32("sam_input.bin", x.numpy())
        clicks = [(7, 9), (20, 25), (12, 40), (28, 2), (0, 49)]  # (row, col)
        masks, iou = predict(sam, x, input_size, img.shape[:2],
                             [(c, r) for r, c in clicks])
        save_f32("sam_point_logits.bin", masks.numpy())
        best = iou.argmax(dim=1)
        chosen = masks[torch.arange(len(clicks)), best] > 0
        save_u8("sam_point_masks.bin", chosen.numpy())

        # the automatic mask generator on the image: 8 x 8 points, batches of 10
        params = {"points_per_side": 8, "points_per_batch": 10, "pred_iou_thresh": 0.86,
                  "stability_score_thresh": 0.9, "stability_score_offset": 1.0,
                  "box_nms_thresh": 0.7, "min_mask_region_area": 6}
        h, w = img.shape[:2]
        points = point_grid(params["points_per_side"]) * np.array([[w, h]])
        all_logits, all_iou = [], []
        for b in range(0, len(points), params["points_per_batch"]):
            m, q = predict(sam, x, input_size, (h, w),
                           points[b:b + params["points_per_batch"]].tolist())
            all_logits.append(m.flatten(0, 1))
            all_iou.append(q.flatten(0, 1))
        amg = select(torch.cat(all_logits), torch.cat(all_iou), params)
        amg.sort(key=lambda m: -int(m.sum()))  # what Segment gives without post-processing
        save_u8("sam_amg_masks.bin", np.stack(amg) if amg else np.zeros((0, h, w)))

    # the selection on fixed logits: bumps with holes, islands and near duplicates
    fh, fw, n = 24, 40, 30
    yy, xx = np.mgrid[0:fh, 0:fw]
    logits = []
    for k in range(n):
        if k % 6 == 5:  # a near duplicate of the previous one, for the suppression
            logits.append(logits[-1] + RNG.normal(0, 0.3, (fh, fw)))
            continue
        cy, cx = RNG.uniform(0, fh), RNG.uniform(0, fw)
        r = RNG.uniform(3, 9) if k % 5 else RNG.uniform(1.5, 2.5)
        amplitude = 1.5 if k % 7 == 3 else 8  # a soft edge: an unstable mask
        l = amplitude * (1 - ((yy - cy) ** 2 + (xx - cx) ** 2) / r ** 2) + \
            RNG.normal(0, 0.6, (fh, fw))
        if k % 3 == 0:
            l[int(cy) % fh, int(cx) % fw] = -5  # a one-pixel hole
        if k % 4 == 0:
            l[(int(cy) + 11) % fh, (int(cx) + 17) % fw] = 5  # a one-pixel island
        logits.append(l)
    logits = torch.tensor(np.stack(logits), dtype=torch.float32)
    iou = torch.tensor(RNG.uniform(0.8, 1.0, n), dtype=torch.float32)
    fixed_params = {"pred_iou_thresh": 0.85, "stability_score_thresh": 0.7,
                    "stability_score_offset": 1.0, "box_nms_thresh": 0.7,
                    "min_mask_region_area": 3}
    selected = select(logits, iou, fixed_params)
    save_f32("amg_logits.bin", logits.numpy())
    save_f32("amg_iou.bin", iou.numpy())
    save_u8("amg_masks.bin", np.stack(selected))
    return {"image_rows": int(img.shape[0]), "image_cols": int(img.shape[1]),
            "input_size": list(input_size), "clicks": clicks, "amg_params": params,
            "amg_masks": len(amg), "fixed": {"n": n, "rows": fh, "cols": fw,
                                             "params": fixed_params, "kept": len(selected)}}


def write_bad_files():
    with open(os.path.join(OUT, "not_torchscript.pt"), "w") as f:
        f.write("this is not a TorchScript archive\n")
    with open(os.path.join(OUT, "not_merges.txt"), "w") as f:
        f.write("#version\nonly_one_symbol_here\n")


def main():
    tok, cases = write_tokenizer()
    report = {"tokenizer": {"vocab_size": tok.vocab_size, "cases": cases}}
    report["clip"] = write_clip(tok)
    report["sam"] = write_sam()
    write_bad_files()
    with open(os.path.join(OUT, "reference.json"), "w", encoding="utf-8") as f:
        json.dump(report, f, ensure_ascii=False)
    with open(os.path.join(OUT, "done"), "w") as f:
        f.write("ok\n")


if __name__ == "__main__":
    main()
